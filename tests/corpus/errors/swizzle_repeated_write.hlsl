// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    float4 v = 0.0f;
    v.xx = float2(1.0f, 2.0f);
    return v;
}
