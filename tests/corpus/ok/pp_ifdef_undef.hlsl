// ARGS: -E main -T ps_5_0
// #ifdef, #ifndef and #undef.
#define FEATURE_A
#ifndef FEATURE_B
#define FEATURE_B 1
#endif
#undef FEATURE_A

float4 main() : SV_Target
{
    float r = 0.0f;
#ifdef FEATURE_A
    r = 100.0f;
#endif
#ifdef FEATURE_B
    r += FEATURE_B;
#endif
    return float4(r, 0.0f, 0.0f, 1.0f);
}
