// Helper included by pp_include.hlsl.
#ifndef HELPER_HLSLI
#define HELPER_HLSLI

static const float kHelperScale = 0.5f;

float3 HalfOf(float3 v)
{
    return v * kHelperScale;
}

#endif
