// ARGS: -E main -T ps_5_0
// continue skips to the loop step.
float4 main() : SV_Target
{
    int odd = 0;
    for (int i = 0; i < 10; ++i)
    {
        if (i % 2 == 0)
            continue;
        odd += i;
    }
    return float4(odd, 0.0f, 0.0f, 1.0f);
}
