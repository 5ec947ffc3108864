// ARGS: -E main -T vs_5_0
// mul(M, v): v is a column vector; float3x4 times float4 gives float3.
cbuffer cb : register(b0)
{
    float3x4 gM;
};

float4 main(float4 posL : POSITION) : SV_POSITION
{
    float3 a = mul(gM, posL);
    return float4(a, 1.0f);
}
