// ARGS: -E main -T ps_5_0
// mul(A, B) is the matrix product: float2x3 times float3x4 gives float2x4.
cbuffer cb : register(b0)
{
    float2x3 gA;
    float3x4 gB;
    float4x4 gC;
};

float4 main() : SV_Target
{
    float2x4 p = mul(gA, gB);
    float4x4 q = mul(gC, gC);
    return p[1] + q[0];
}
