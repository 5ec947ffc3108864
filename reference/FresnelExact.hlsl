//=============================================================================
// FresnelExact.hlsl -- Default.hlsl with the exact Fresnel equations instead of Schlick's.
//
// BlinnPhong in LightingUtil.hlsl picks FresnelExact when FRESNEL_EXACT is 1; everything
// else (cbuffers, entry points, light counts) is Default.hlsl's, so the two shaders differ
// only in the Fresnel term and can be timed and compared against each other.
//=============================================================================

#ifndef FRESNEL_EXACT
    #define FRESNEL_EXACT 1
#endif

#include "Default.hlsl"
