// ARGS: -E main -T ps_5_0
// half and double scalars and vectors, and their conversions to float.
cbuffer cb : register(b0)
{
    double gD;
    float gF;
};

float4 main() : SV_Target
{
    half h = 0.5h;
    half3 hv = half3(h, h, h);
    double d = gD * 2.0l;
    float f = (float)d + gF;
    min16float mf = 1.0f;
    return float4(hv, f + mf);
}
