// ARGS: -E main -T ps_5_0
// A Luna-style lighting function: Schlick Fresnel, Blinn-Phong, one directional light.
struct Light
{
    float3 Strength;
    float FalloffStart;
    float3 Direction;
    float FalloffEnd;
    float3 Position;
    float SpotPower;
};

struct Material
{
    float4 DiffuseAlbedo;
    float3 FresnelR0;
    float Shininess;
};

cbuffer cbPass : register(b0)
{
    float3 gEyePosW;
    float gRoughness;
    float4 gDiffuseAlbedo;
    float3 gFresnelR0;
    Light gLight;
};

float3 SchlickFresnel(float3 R0, float3 normal, float3 lightVec)
{
    float cosIncidentAngle = saturate(dot(normal, lightVec));
    float f0 = 1.0f - cosIncidentAngle;
    float3 reflectPercent = R0 + (1.0f - R0) * (f0 * f0 * f0 * f0 * f0);
    return reflectPercent;
}

float3 BlinnPhong(float3 lightStrength, float3 lightVec, float3 normal, float3 toEye, Material mat)
{
    const float m = mat.Shininess * 256.0f;
    float3 halfVec = normalize(toEye + lightVec);
    float roughnessFactor = (m + 8.0f) * pow(max(dot(halfVec, normal), 0.0f), m) / 8.0f;
    float3 fresnelFactor = SchlickFresnel(mat.FresnelR0, halfVec, lightVec);
    float3 specAlbedo = fresnelFactor * roughnessFactor;
    specAlbedo = specAlbedo / (specAlbedo + 1.0f);
    return (mat.DiffuseAlbedo.rgb + specAlbedo) * lightStrength;
}

float3 ComputeDirectionalLight(Light L, Material mat, float3 normal, float3 toEye)
{
    float3 lightVec = -L.Direction;
    float ndotl = max(dot(lightVec, normal), 0.0f);
    float3 lightStrength = L.Strength * ndotl;
    return BlinnPhong(lightStrength, lightVec, normal, toEye, mat);
}

float4 main(float4 posH : SV_POSITION, float3 posW : POSITION, float3 normalW : NORMAL)
    : SV_Target
{
    normalW = normalize(normalW);
    float3 toEyeW = normalize(gEyePosW - posW);
    Material mat = { gDiffuseAlbedo, gFresnelR0, 1.0f - gRoughness };
    float3 lit = ComputeDirectionalLight(gLight, mat, normalW, toEyeW);
    return float4(lit, gDiffuseAlbedo.a);
}
