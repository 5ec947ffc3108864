// ARGS: -E main -T ps_5_0
// The scalar and vector forms of mul: s*s, s*v, v*s, s*M, M*s, and v.v (a dot product).
cbuffer cb : register(b0)
{
    float gS;
    float3 gV;
    float2x2 gM;
};

float4 main() : SV_Target
{
    float a = mul(gS, 2.0f);
    float3 b = mul(gS, gV);
    float3 c = mul(gV, gS);
    float2x2 d = mul(gS, gM);
    float2x2 e = mul(gM, gS);
    float f = mul(gV, gV);
    return float4(a + f, b.x + c.y, d[0][1], e[1][0]);
}
