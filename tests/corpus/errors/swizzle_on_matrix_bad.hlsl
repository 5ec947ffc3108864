// ARGS: -E main -T ps_5_0
cbuffer cb : register(b0)
{
    float2x2 gM;
};

float4 main() : SV_Target
{
    return gM._33;
}
