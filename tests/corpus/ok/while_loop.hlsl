// ARGS: -E main -T ps_5_0
// A while loop whose condition reads a variable the body updates.
float4 main() : SV_Target
{
    float x = 16.0f;
    int steps = 0;
    while (x > 1.0f)
    {
        x /= 2.0f;
        steps++;
    }
    return float4(x, steps, 0.0f, 1.0f);
}
