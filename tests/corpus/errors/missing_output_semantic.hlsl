// ARGS: -E main -T ps_5_0
float4 main()
{
    return 1.0f;
}
