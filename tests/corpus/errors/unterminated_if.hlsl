// ARGS: -E main -T ps_5_0
#if 1
float4 main() : SV_Target
{
    return 1.0f;
}
