// ARGS: -E main -T vs_5_0
// mul(v, M): v is a row vector; float4 times float4x3 gives float3.
cbuffer cb : register(b0)
{
    float4x3 gM;
    float4x4 gViewProj;
};

float4 main(float4 posL : POSITION) : SV_POSITION
{
    float3 a = mul(posL, gM);
    float4 h = mul(posL, gViewProj);
    return h + float4(a, 0.0f);
}
