// ARGS: -E main -T ps_5_0
// in, out and inout parameters; out/inout arguments are l-values.
void Split(in float4 v, out float3 rgb, out float a)
{
    rgb = v.rgb;
    a = v.a;
}

void Accumulate(inout float3 sum, float3 x)
{
    sum += x;
}

cbuffer cb : register(b0)
{
    float4 gColor;
};

float4 main() : SV_Target
{
    float3 rgb;
    float a;
    Split(gColor, rgb, a);
    float3 total = 0.0f;
    Accumulate(total, rgb);
    Accumulate(total, rgb);
    return float4(total, a);
}
