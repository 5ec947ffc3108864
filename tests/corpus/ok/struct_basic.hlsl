// ARGS: -E main -T ps_5_0
// A struct declaration, a local of that type, member writes and reads.
struct Surface
{
    float3 albedo;
    float roughness;
};

float4 main() : SV_Target
{
    Surface s;
    s.albedo = float3(0.5f, 0.25f, 1.0f);
    s.roughness = 0.75f;
    return float4(s.albedo, s.roughness);
}
