// ARGS: -E main -T ps_5_0
// Mixed int/uint/float arithmetic promotes to the higher type; assignment converts.
cbuffer cb : register(b0)
{
    int gI;
    uint gU;
    float gF;
};

float4 main() : SV_Target
{
    float a = gI * gF;
    uint b = gI + gU;
    int c = gF;
    float3 v = int3(1, 2, 3);
    float d = gI / 2;
    return float4(a, b, c, d + v.x);
}
