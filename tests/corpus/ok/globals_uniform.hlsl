// ARGS: -E main -T ps_5_0
// A non-static global outside any cbuffer is a uniform of the implicit $Globals cbuffer.
float4 gTint;
uniform float gAlpha;

float4 main() : SV_Target
{
    return float4(gTint.rgb, gAlpha);
}
