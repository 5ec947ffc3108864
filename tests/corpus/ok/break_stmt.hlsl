// ARGS: -E main -T ps_5_0
// break leaves the innermost loop.
cbuffer cb : register(b0)
{
    float gLimit;
};

float4 main() : SV_Target
{
    float x = 0.0f;
    for (int i = 0; i < 100; ++i)
    {
        if (x > gLimit)
            break;
        x += 0.25f;
    }
    return float4(x, 0.0f, 0.0f, 1.0f);
}
