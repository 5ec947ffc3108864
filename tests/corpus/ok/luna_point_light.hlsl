// ARGS: -E main -T ps_5_0
// Luna's point light attenuation: linear falloff between FalloffStart and FalloffEnd.
struct Light
{
    float3 Strength;
    float FalloffStart;
    float3 Direction;
    float FalloffEnd;
    float3 Position;
    float SpotPower;
};

cbuffer cbPass : register(b0)
{
    Light gLights[4];
    int gNumLights;
};

float CalcAttenuation(float d, float falloffStart, float falloffEnd)
{
    return saturate((falloffEnd - d) / (falloffEnd - falloffStart));
}

float4 main(float3 posW : POSITION, float3 normal : NORMAL) : SV_Target
{
    float3 result = 0.0f;
    for (int i = 0; i < gNumLights; ++i)
    {
        float3 lightVec = gLights[i].Position - posW;
        float d = length(lightVec);
        if (d > gLights[i].FalloffEnd)
            continue;
        lightVec /= d;
        float ndotl = max(dot(lightVec, normal), 0.0f);
        float att = CalcAttenuation(d, gLights[i].FalloffStart, gLights[i].FalloffEnd);
        result += gLights[i].Strength * ndotl * att;
    }
    return float4(result, 1.0f);
}
