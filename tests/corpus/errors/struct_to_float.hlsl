// ARGS: -E main -T ps_5_0
struct Material
{
    float4 DiffuseAlbedo;
};

float4 main() : SV_Target
{
    Material mat = (Material)0;
    float x = mat;
    return x;
}
