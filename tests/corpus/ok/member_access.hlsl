// ARGS: -E main -T ps_5_0
// Member access through cbuffer struct members, arrays of structs and chains.
struct Light
{
    float3 Strength;
    float FalloffStart;
    float3 Direction;
    float FalloffEnd;
};

cbuffer cbPass : register(b0)
{
    Light gLights[2];
};

float4 main() : SV_Target
{
    Light l = gLights[1];
    float3 s = gLights[0].Strength + l.Direction;
    return float4(s, gLights[1].FalloffEnd - l.FalloffStart);
}
