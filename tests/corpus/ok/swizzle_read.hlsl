// ARGS: -E main -T ps_5_0
// Swizzle reads: xyzw and rgba sets, repeats, reordering, scalar swizzles.
cbuffer cb : register(b0)
{
    float4 gV;
    float gS;
};

float4 main() : SV_Target
{
    float3 a = gV.xyz;
    float2 b = gV.wx;
    float4 c = gV.bgra;
    float4 d = gV.xxxx;
    float3 e = gS.xxx;
    float f = gV.z;
    float2 g = gV.zyx.yx;
    return float4(a + c.xyz + d.xyz + e, b.x + f + g.y);
}
