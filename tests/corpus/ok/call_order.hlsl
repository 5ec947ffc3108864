// ARGS: -E main -T ps_5_0
// Call order: functions are emitted callees first; calls in conditions and loop headers.
float Leaf(float x) { return x + 1.0f; }

float Middle(float x) { return Leaf(x) * 2.0f; }

bool Keep(int i) { return i < 3; }

float4 main() : SV_Target
{
    float r = 0.0f;
    for (int i = 0; Keep(i); ++i)
    {
        if (Middle(r) > 10.0f)
            break;
        r = Leaf(r);
    }
    return float4(r, 0.0f, 0.0f, 1.0f);
}
