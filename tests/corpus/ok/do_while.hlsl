// ARGS: -E main -T ps_5_0
// do/while runs its body once before testing.
float4 main() : SV_Target
{
    int n = 10;
    float acc = 0.0f;
    do
    {
        acc += n;
        n--;
    } while (n > 5);
    return float4(acc, n, 0.0f, 1.0f);
}
