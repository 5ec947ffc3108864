// ARGS: -E main -T ps_5_0
cbuffer cbPerObject : register(b0)
{
    float4 gColor;
};

float4 main() : SV_Target
{
    gColor = 1.0f;
    return gColor;
}
