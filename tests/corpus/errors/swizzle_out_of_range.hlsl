// ARGS: -E main -T ps_5_0
float4 main(float2 uv : TEXCOORD) : SV_Target
{
    float z = uv.z;
    return z;
}
