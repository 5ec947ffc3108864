// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    return;
}
