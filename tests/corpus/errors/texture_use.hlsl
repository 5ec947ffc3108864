// ARGS: -E main -T ps_5_0
Texture2D gDiffuseMap : register(t0);
SamplerState gsamLinear : register(s0);

float4 main(float2 uv : TEXCOORD) : SV_Target
{
    return gDiffuseMap.Sample(gsamLinear, uv);
}
