// ARGS: -E main -T ps_5_0
// Nested blocks open scopes; an inner declaration shadows an outer one.
float4 main() : SV_Target
{
    float x = 1.0f;
    {
        float x = 2.0f;
        {
            x = x + 10.0f;
        }
    }
    {
        float y = x * 3.0f;
        x = y;
    }
    return float4(x, 0.0f, 0.0f, 1.0f);
}
