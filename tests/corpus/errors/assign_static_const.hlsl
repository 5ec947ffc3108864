// ARGS: -E main -T ps_5_0
static const float kScale = 2.0f;

float4 main() : SV_Target
{
    kScale = 3.0f;
    return kScale;
}
