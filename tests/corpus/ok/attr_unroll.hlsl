// ARGS: -E main -T ps_5_0
// [unroll] before a for loop, with and without a count.
float4 main() : SV_Target
{
    float sum = 0.0f;
    [unroll]
    for (int i = 0; i < 4; ++i)
    {
        sum += i;
    }
    [unroll(2)]
    for (int j = 0; j < 2; j++)
    {
        sum *= 2.0f;
    }
    return sum;
}
