// ARGS: -E main -T ps_5_0
float Scale(float x, float s)
{
    return x * s;
}

float4 main() : SV_Target
{
    return Scale(1.0f);
}
