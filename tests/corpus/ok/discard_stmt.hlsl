// ARGS: -E main -T ps_5_0
// discard in a pixel shader (alpha test).
cbuffer cb : register(b0)
{
    float4 gColor;
};

float4 main() : SV_Target
{
    if (gColor.a < 0.1f)
        discard;
    return gColor;
}
