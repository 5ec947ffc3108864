// ARGS: -E main -T ps_5_0
// ?: with a scalar condition, nested, and with operands of different types.
cbuffer cb : register(b0)
{
    float gX;
    int gMode;
};

float4 main() : SV_Target
{
    float s = gX > 0.0f ? 1.0f : -1.0f;
    float t = gMode == 0 ? 0.0f : gMode == 1 ? 0.5f : 1.0f;
    float u = gX > 1.0f ? gMode : gX;
    return float4(s, t, u, 1.0f);
}
