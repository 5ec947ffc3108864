// ARGS: -E main -T ps_5_0
// return from inside a loop and a branch of a helper function.
float FirstAbove(float threshold)
{
    for (int i = 0; i < 8; ++i)
    {
        if (i > threshold)
            return i;
    }
    return -1.0f;
}

cbuffer cb : register(b0)
{
    float gT;
};

float4 main() : SV_Target
{
    if (gT < 0.0f)
        return float4(0.0f, 0.0f, 0.0f, 1.0f);
    return float4(FirstAbove(gT), 0.0f, 0.0f, 1.0f);
}
