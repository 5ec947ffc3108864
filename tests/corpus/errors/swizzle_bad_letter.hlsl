// ARGS: -E main -T ps_5_0
float4 main(float4 c : COLOR) : SV_Target
{
    return c.xyq;
}
