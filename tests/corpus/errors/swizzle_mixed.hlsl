// ARGS: -E main -T ps_5_0
float4 main(float4 c : COLOR) : SV_Target
{
    float2 v = c.xg;
    return float4(v, 0.0f, 1.0f);
}
