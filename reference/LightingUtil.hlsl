//=============================================================================
// LightingUtil.hlsl -- the lighting model of the seed notes (Luna, DirectX 12, chapter 8).
//
//   LitColor = A_L (x) m_d
//            + max(L.n, 0) * B_L (x) (m_d + R_F(alpha_h) * (m + 8) / 8 * (n.h)^m)
//
// Light and Material follow the HLSL packing rules: each float3 is followed by a float that
// fills the rest of its 16-byte register, so a Light is exactly three registers (48 bytes).
// All vectors passed in are assumed to be unit length unless a comment says otherwise.
//
// Knobs (each has a default so the file compiles on its own):
//   NUM_DIR_LIGHTS, NUM_POINT_LIGHTS, NUM_SPOT_LIGHTS  light counts; gLights is laid out
//       [directional..., point..., spot...]; the total must not exceed MaxLights, and
//       NUM_DIR_LIGHTS must not exceed 3 because shadowFactor is a float3 (one per light).
//   FRESNEL_EXACT  0: Schlick's approximation (the book); 1: the exact unpolarized Fresnel
//       equations for a dielectric (for the accuracy-versus-time study).
//=============================================================================

#define MaxLights 16

#ifndef NUM_DIR_LIGHTS
    #define NUM_DIR_LIGHTS 3
#endif

#ifndef NUM_POINT_LIGHTS
    #define NUM_POINT_LIGHTS 0
#endif

#ifndef NUM_SPOT_LIGHTS
    #define NUM_SPOT_LIGHTS 0
#endif

#ifndef FRESNEL_EXACT
    #define FRESNEL_EXACT 0
#endif

struct Light
{
    float3 Strength;     // colour and intensity of the light (B_L)
    float FalloffStart;  // point and spot lights only
    float3 Direction;    // directional and spot lights only: the way the rays travel
    float FalloffEnd;    // point and spot lights only
    float3 Position;     // point and spot lights only
    float SpotPower;     // spot lights only
};

struct Material
{
    float4 DiffuseAlbedo;  // m_d (rgb) and opacity (a)
    float3 FresnelR0;      // R_F(0 degrees), per colour channel
    float Shininess;       // 1 - roughness, in [0, 1]
};

// Linear falloff: 1 up to falloffStart, 0 from falloffEnd on.
float CalcAttenuation(float d, float falloffStart, float falloffEnd)
{
    return saturate((falloffEnd - d) / (falloffEnd - falloffStart));
}

// Schlick's approximation of the Fresnel reflectance:
//   R_F(theta) = R0 + (1 - R0) * (1 - cos(theta))^5
float3 SchlickFresnel(float3 R0, float3 normal, float3 lightVec)
{
    float cosIncidentAngle = saturate(dot(normal, lightVec));

    float f0 = 1.0f - cosIncidentAngle;
    float3 reflectPercent = R0 + (1.0f - R0) * (f0 * f0 * f0 * f0 * f0);

    return reflectPercent;
}

// The exact Fresnel reflectance of unpolarized light arriving from air at a dielectric.
// The relative index of refraction follows from R0 = ((n - 1) / (n + 1))^2, channel by
// channel:  n = (1 + sqrt(R0)) / (1 - sqrt(R0)).  With g = sqrt(n^2 - 1 + c^2), c = cos(theta):
//   F = 1/2 * ((g - c) / (g + c))^2 * (1 + ((c (g + c) - 1) / (c (g - c) + 1))^2)
// which is R0 at c = 1 and 1 at c = 0.  R0 = 1 (n infinite) and R0 = 0 at c = 0 (0 / 0)
// are outside its domain.
float3 FresnelExact(float3 R0, float3 normal, float3 lightVec)
{
    float c = saturate(dot(normal, lightVec));

    float3 sqrtR0 = sqrt(R0);
    float3 eta = (1.0f + sqrtR0) / (1.0f - sqrtR0);
    float3 g = sqrt(eta * eta - 1.0f + c * c);

    float3 a = (g - c) / (g + c);
    float3 b = (c * (g + c) - 1.0f) / (c * (g - c) + 1.0f);

    return 0.5f * a * a * (1.0f + b * b);
}

// Diffuse plus normalized Blinn-Phong specular, scaled by the light that reaches the point.
float3 BlinnPhong(float3 lightStrength, float3 lightVec, float3 normal, float3 toEye, Material mat)
{
    // Shininess in [0, 1] maps to a specular exponent in [0, 256].
    const float m = mat.Shininess * 256.0f;
    float3 halfVec = normalize(toEye + lightVec);

    // (m + 8) / 8 keeps the reflected energy roughly constant as the lobe narrows.
    // Note: m == 0 with n.h <= 0 evaluates pow(0, 0), which GPUs need not define.
    float roughnessFactor = (m + 8.0f) * pow(max(dot(halfVec, normal), 0.0f), m) / 8.0f;

#if FRESNEL_EXACT
    float3 fresnelFactor = FresnelExact(mat.FresnelR0, halfVec, lightVec);
#else
    float3 fresnelFactor = SchlickFresnel(mat.FresnelR0, halfVec, lightVec);
#endif

    float3 specAlbedo = fresnelFactor * roughnessFactor;

    // The specular term can exceed 1 while we render to a low dynamic range target;
    // squash it into [0, 1) the way the book does.
    specAlbedo = specAlbedo / (specAlbedo + 1.0f);

    return (mat.DiffuseAlbedo.rgb + specAlbedo) * lightStrength;
}

float3 ComputeDirectionalLight(Light L, Material mat, float3 normal, float3 toEye)
{
    // The light vector points back towards the light, against the rays.
    float3 lightVec = -L.Direction;

    // Lambert's cosine law; back-facing light contributes nothing.
    float ndotl = max(dot(lightVec, normal), 0.0f);
    float3 lightStrength = L.Strength * ndotl;

    return BlinnPhong(lightStrength, lightVec, normal, toEye, mat);
}

float3 ComputePointLight(Light L, Material mat, float3 pos, float3 normal, float3 toEye)
{
    float3 lightVec = L.Position - pos;
    float d = length(lightVec);

    // Out of range: skip the rest (a dynamic branch, as the notes suggest).
    if (d > L.FalloffEnd)
        return 0.0f;

    lightVec /= d;

    float ndotl = max(dot(lightVec, normal), 0.0f);
    float3 lightStrength = L.Strength * ndotl;

    float att = CalcAttenuation(d, L.FalloffStart, L.FalloffEnd);
    lightStrength *= att;

    return BlinnPhong(lightStrength, lightVec, normal, toEye, mat);
}

float3 ComputeSpotLight(Light L, Material mat, float3 pos, float3 normal, float3 toEye)
{
    float3 lightVec = L.Position - pos;
    float d = length(lightVec);

    if (d > L.FalloffEnd)
        return 0.0f;

    lightVec /= d;

    float ndotl = max(dot(lightVec, normal), 0.0f);
    float3 lightStrength = L.Strength * ndotl;

    float att = CalcAttenuation(d, L.FalloffStart, L.FalloffEnd);
    lightStrength *= att;

    // k_spot = max(-L.d, 0)^s: full strength on the axis, fading with the angle off it.
    float spotFactor = pow(max(dot(-lightVec, L.Direction), 0.0f), L.SpotPower);
    lightStrength *= spotFactor;

    return BlinnPhong(lightStrength, lightVec, normal, toEye, mat);
}

// Sums every light over the point.  gLights holds the directional lights first, then the
// point lights, then the spot lights; shadowFactor scales the directional lights only.
float4 ComputeLighting(Light gLights[MaxLights], Material mat,
                       float3 pos, float3 normal, float3 toEye,
                       float3 shadowFactor)
{
    float3 result = 0.0f;

    int i = 0;

#if (NUM_DIR_LIGHTS > 0)
    for (i = 0; i < NUM_DIR_LIGHTS; ++i)
    {
        result += shadowFactor[i] * ComputeDirectionalLight(gLights[i], mat, normal, toEye);
    }
#endif

#if (NUM_POINT_LIGHTS > 0)
    for (i = NUM_DIR_LIGHTS; i < NUM_DIR_LIGHTS + NUM_POINT_LIGHTS; ++i)
    {
        result += ComputePointLight(gLights[i], mat, pos, normal, toEye);
    }
#endif

#if (NUM_SPOT_LIGHTS > 0)
    for (i = NUM_DIR_LIGHTS + NUM_POINT_LIGHTS;
         i < NUM_DIR_LIGHTS + NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS; ++i)
    {
        result += ComputeSpotLight(gLights[i], mat, pos, normal, toEye);
    }
#endif

    return float4(result, 0.0f);
}
