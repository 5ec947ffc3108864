// ARGS: -E main -T ps_5_0
// #if/#elif/#else with defined() and integer arithmetic in the conditions.
#define QUALITY 2
#define USE_FOG

float4 main() : SV_Target
{
#if QUALITY == 1
    float q = 1.0f;
#elif QUALITY == 2 && defined(USE_FOG)
    float q = 2.0f;
#else
    float q = 3.0f;
#endif
#if (QUALITY * 4 + 1) % 3 == 0 || !defined(NOT_DEFINED)
    q += 10.0f;
#endif
#if 0
    this is not HLSL and must be skipped
#endif
    return float4(q, 0.0f, 0.0f, 1.0f);
}
