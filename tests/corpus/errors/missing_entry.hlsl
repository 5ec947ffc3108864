// ARGS: -E main -T ps_5_0
float4 PS() : SV_Target
{
    return 1.0f;
}
