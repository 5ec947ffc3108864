// ARGS: -E main -T ps_5_0
// Implicit vector truncation is allowed, with a warning each time.
cbuffer cb : register(b0)
{
    float4 gV;
};

float Take(float2 x) { return x.x + x.y; }

float4 main() : SV_Target
{
    float3 t = gV;
    float s = Take(t);
    return float4(t, s);
}
