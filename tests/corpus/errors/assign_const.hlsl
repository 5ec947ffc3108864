// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    const float k = 2.0f;
    k += 1.0f;
    return k;
}
