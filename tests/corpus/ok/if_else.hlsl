// ARGS: -E main -T ps_5_0
// if, if/else and an else-if chain.
cbuffer cb : register(b0)
{
    float gX;
};

float4 main() : SV_Target
{
    float r = 0.0f;
    if (gX > 0.5f)
        r = 1.0f;
    if (gX < 0.0f)
    {
        r = -1.0f;
    }
    else if (gX == 0.0f)
    {
        r = 0.5f;
    }
    else
    {
        r = r + gX;
    }
    return float4(r, r, r, 1.0f);
}
