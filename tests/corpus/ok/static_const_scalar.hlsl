// ARGS: -E main -T ps_5_0
// static const scalars and a static (mutable, per-invocation) global.
static const float PI = 3.14159265f;
static const int COUNT = 4;
static float gAccum = 1.0f;

float4 main() : SV_Target
{
    gAccum = gAccum * 2.0f;
    return float4(PI, COUNT, gAccum, 1.0f);
}
