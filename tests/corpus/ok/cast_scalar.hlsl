// ARGS: -E main -T ps_5_0
// Casts between scalar types.
cbuffer cb : register(b0)
{
    float gF;
    int gI;
};

float4 main() : SV_Target
{
    int i = (int)gF;
    uint u = (uint)gI;
    bool b = (bool)gF;
    float f = (float)gI;
    double d = (double)gF;
    return float4(i, u, b, f + (float)d);
}
