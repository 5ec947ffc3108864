// ARGS: -E main -T ps_5_0
// Arithmetic operators on floats and ints, unary minus and plus.
cbuffer cb : register(b0)
{
    float gA;
    float gB;
    int gI;
    int gJ;
};

float4 main() : SV_Target
{
    float f = gA + gB - gA * gB / gB;
    float m = gA % gB;
    int q = gI / gJ;
    int r = gI % gJ;
    float n = -gA + +gB;
    int k = -gI;
    return float4(f, m, q + r, n + k);
}
