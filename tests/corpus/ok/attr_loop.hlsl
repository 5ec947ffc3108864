// ARGS: -E main -T ps_5_0
// [loop] on a while loop and [branch] on an if.
cbuffer cb : register(b0)
{
    int gCount;
};

float4 main() : SV_Target
{
    int n = 0;
    float x = 1.0f;
    [loop]
    while (n < gCount)
    {
        x = x * 0.5f;
        n = n + 1;
    }
    [branch]
    if (x < 0.1f)
    {
        x = 0.1f;
    }
    return float4(x, x, x, 1.0f);
}
