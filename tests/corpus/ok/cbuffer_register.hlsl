// ARGS: -E main -T ps_5_0
// A cbuffer bound to a register; its members are read-only uniforms.
cbuffer cbPerObject : register(b0)
{
    float4 gColor;
    float gScale;
};

float4 main() : SV_Target
{
    return gColor * gScale;
}
