// ARGS: -E main -T ps_5_0
// Nested loops; break and continue bind to the innermost loop.
float4 main() : SV_Target
{
    float count = 0.0f;
    for (int i = 0; i < 4; ++i)
    {
        int j = 0;
        while (true)
        {
            j++;
            if (j == i)
                continue;
            if (j > 3)
                break;
            count += 1.0f;
        }
    }
    return float4(count, 0.0f, 0.0f, 1.0f);
}
