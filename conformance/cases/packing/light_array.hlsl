// description = """
// Luna's Light (float3, float, float3, float, float3, float) is exactly three registers: an
// array of 3 has stride 48, and the float after it starts at 144."""
// kind = "cbuffer"
// tags = ["packing", "light"]
struct Light
{
    float3 Strength;
    float  FalloffStart;
    float3 Direction;
    float  FalloffEnd;
    float3 Position;
    float  SpotPower;
};

cbuffer Trap : register(b0)
{
    float4 ambient;
    Light  lights[3];
    float  tail;
};
