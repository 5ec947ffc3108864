// ARGS: -E main -T vs_5_0
// A vertex shader with separate input parameters and an out parameter.
cbuffer cb : register(b0)
{
    float4x4 gMVP;
};

void main(float3 pos : POSITION, float2 uv : TEXCOORD0,
          out float4 posH : SV_POSITION, out float2 uvOut : TEXCOORD0)
{
    posH = mul(float4(pos, 1.0f), gMVP);
    uvOut = uv;
}
