// ARGS: -E main -T ps_5_0
// for loops: a full header, an empty header part, and a comma-free step.
float4 main() : SV_Target
{
    float sum = 0.0f;
    for (int i = 0; i < 3; i++)
    {
        sum += 1.0f;
    }
    int k = 0;
    for (; k < 2;)
    {
        k += 1;
    }
    return float4(sum, k, 0.0f, 1.0f);
}
