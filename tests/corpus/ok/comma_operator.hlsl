// ARGS: -E main -T ps_5_0
// The comma operator in for headers and expressions: operands run left to right.
float4 main() : SV_Target
{
    int i, j;
    float acc = 0.0f;
    for (i = 0, j = 10; i < j; i++, j--)
    {
        acc += 1.0f;
    }
    float last = (acc = acc * 2.0f, acc + 1.0f);
    return float4(acc, last, i, j);
}
