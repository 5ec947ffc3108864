// ARGS: -E main -T ps_5_0
// saturate clamp min max step smoothstep mad isnan isinf all any transpose determinant.
cbuffer cb : register(b0)
{
    float4 gV;
    float3x3 gM;
    float gS;
};

float4 main() : SV_Target
{
    float4 a = saturate(gV) + clamp(gV, 0.25f, 0.75f) + min(gV, gS) + max(gV, 1.0f);
    float4 b = step(0.5f, gV) + smoothstep(0.0f, 1.0f, gV) + mad(gV, gS, 1.0f);
    bool4 nan = isnan(gV);
    bool4 inf = isinf(gV);
    bool anyBad = any(nan) || any(inf);
    bool allPos = all(gV > 0.0f);
    float3x3 t = transpose(gM);
    float det = determinant(gM);
    return a + b + float4(t[0], det) + (anyBad ? 1.0f : 0.0f) + allPos;
}
