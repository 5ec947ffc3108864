// ARGS: -E main -T ps_5_0
// A pixel shader returning a struct with two render targets.
struct PixelOut
{
    float4 Color : SV_Target0;
    float4 Normal : SV_Target1;
};

PixelOut main(float3 normal : NORMAL)
{
    PixelOut o;
    o.Color = float4(1.0f, 0.0f, 0.0f, 1.0f);
    o.Normal = float4(normal, 0.0f);
    return o;
}
