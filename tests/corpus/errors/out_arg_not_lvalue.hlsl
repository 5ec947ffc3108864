// ARGS: -E main -T ps_5_0
void Fill(out float x)
{
    x = 1.0f;
}

float4 main() : SV_Target
{
    float a = 0.0f;
    Fill(a + 1.0f);
    return a;
}
