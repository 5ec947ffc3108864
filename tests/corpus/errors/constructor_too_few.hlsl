// ARGS: -E main -T ps_5_0
float4 main(float2 uv : TEXCOORD) : SV_Target
{
    return float4(uv, 1.0f);
}
