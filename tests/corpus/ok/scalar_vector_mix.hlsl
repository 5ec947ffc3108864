// ARGS: -E main -T ps_5_0
// float1 is a one-component vector; scalar/float1 mixing and float1 to float3 splat.
cbuffer cb : register(b0)
{
    float1 gOne;
    float3 gV;
};

float4 main() : SV_Target
{
    float s = gOne;
    float3 v = gV * gOne.x;
    float1 t = s + 1.0f;
    return float4(v, t.x);
}
