// ARGS: -E main -T ps_5_0
// Swizzle write masks: single, contiguous, reordered, and compound assignment.
float4 main() : SV_Target
{
    float4 v = 0.0f;
    v.x = 1.0f;
    v.zw = float2(2.0f, 3.0f);
    v.gr = float2(4.0f, 5.0f);
    v.yz += 1.0f;
    float3 u = 1.0f;
    u.zx *= float2(2.0f, 3.0f);
    return v + float4(u, 0.0f);
}
