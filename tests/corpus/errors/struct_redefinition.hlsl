// ARGS: -E main -T ps_5_0
struct Light
{
    float3 Strength;
};

struct Light
{
    float3 Direction;
};

float4 main() : SV_Target
{
    return 0.0f;
}
