// ARGS: -E main -T ps_5_0
float F(float x) { return x; }
float F(float y) { return y * 2.0f; }

float4 main() : SV_Target
{
    return F(1.0f);
}
