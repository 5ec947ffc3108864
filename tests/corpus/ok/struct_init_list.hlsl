// ARGS: -E main -T ps_5_0
// A struct initialised from a brace list of values (flattened in field order).
struct Material
{
    float4 DiffuseAlbedo;
    float3 FresnelR0;
    float Shininess;
};

cbuffer cbMaterial : register(b0)
{
    float4 gAlbedo;
    float3 gR0;
    float gRoughness;
};

float4 main() : SV_Target
{
    const float shininess = 1.0f - gRoughness;
    Material mat = { gAlbedo, gR0, shininess };
    return mat.DiffuseAlbedo * mat.Shininess + float4(mat.FresnelR0, 0.0f);
}
