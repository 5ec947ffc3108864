// ARGS: -E main -T ps_5_0
// typedef names a type; the alias is the same type as its target.
typedef float3 Color;
typedef float4x4 Transform;

struct Surface
{
    Color albedo;
};

cbuffer cb : register(b0)
{
    Transform gXform;
};

float4 main() : SV_Target
{
    Surface s;
    s.albedo = (Color)0.5f;
    Color c = s.albedo;
    return mul(float4(c, 1.0f), gXform);
}
