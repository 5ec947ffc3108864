// ARGS: -E main -T ps_5_0
// Operators on matrices are component-wise (the product is mul, not *).
cbuffer cb : register(b0)
{
    float2x2 gA;
    float2x2 gB;
};

float4 main() : SV_Target
{
    float2x2 p = gA * gB;
    float2x2 s = gA + gB - 1.0f;
    float2x2 n = -gA;
    return float4(p[0], s[1] + n[0]);
}
