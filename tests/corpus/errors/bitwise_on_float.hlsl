// ARGS: -E main -T ps_5_0
float4 main(float a : TEXCOORD) : SV_Target
{
    float b = a & 1.0f;
    return b;
}
