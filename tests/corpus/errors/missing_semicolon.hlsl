// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    float x = 1.0f
    return x;
}
