// ARGS: -E main -T ps_5_0
float Odd(int n);

float Even(int n)
{
    if (n == 0)
        return 1.0f;
    return Odd(n - 1);
}

float Odd(int n)
{
    if (n == 0)
        return 0.0f;
    return Even(n - 1);
}

float4 main() : SV_Target
{
    return Even(4);
}
