// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    if (true)
    {
        return 1.0f;
    return 0.0f;
}
