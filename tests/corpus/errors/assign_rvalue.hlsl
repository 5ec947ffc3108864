// ARGS: -E main -T ps_5_0
float4 main() : SV_Target
{
    float a = 1.0f;
    float b = 2.0f;
    (a + b) = 3.0f;
    return a;
}
