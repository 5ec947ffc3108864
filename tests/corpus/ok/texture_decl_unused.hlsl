// ARGS: -E main -T ps_5_0
// Texture and sampler declarations parse; a shader that does not use them compiles.
Texture2D gDiffuseMap : register(t0);
SamplerState gsamLinear : register(s0);

float4 main(float2 uv : TEXCOORD) : SV_Target
{
    return float4(uv, 0.0f, 1.0f);
}
