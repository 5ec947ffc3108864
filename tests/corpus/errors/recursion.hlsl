// ARGS: -E main -T ps_5_0
float Fact(float n)
{
    return n <= 1.0f ? 1.0f : n * Fact(n - 1.0f);
}

float4 main() : SV_Target
{
    return Fact(4.0f);
}
