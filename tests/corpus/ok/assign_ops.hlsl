// ARGS: -E main -T ps_5_0
// Arithmetic assignment operators on floats, vectors and ints.
float4 main() : SV_Target
{
    float f = 1.0f;
    f += 2.0f;
    f -= 0.5f;
    f *= 4.0f;
    f /= 2.0f;
    f %= 3.0f;
    float3 v = float3(1.0f, 2.0f, 3.0f);
    v *= 2.0f;
    v += float3(0.5f, 0.5f, 0.5f);
    int i = 7;
    i %= 4;
    i /= 2;
    return float4(v, f + i);
}
