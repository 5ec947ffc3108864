// ARGS: -E main -T ps_5_0
// Matrix element swizzles: one-based _11 and zero-based _m21 forms, read and write.
cbuffer cb : register(b0)
{
    float3x3 gM;
};

float4 main() : SV_Target
{
    float3x3 m = gM;
    m._m21 = 7.0f;
    float2 d = gM._11_22;
    return float4(d, m._32, gM._m00);
}
