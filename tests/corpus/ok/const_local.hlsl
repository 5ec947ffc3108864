// ARGS: -E main -T ps_5_0
// const locals and const parameters are read-only but usable in expressions.
float Scale(const float x)
{
    const float k = 2.0f;
    return x * k;
}

float4 main() : SV_Target
{
    const float3 base = float3(0.1f, 0.2f, 0.3f);
    const int n = 3;
    return float4(base * Scale(n), 1.0f);
}
