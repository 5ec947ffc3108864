//=============================================================================
// NormalTransform.hlsl -- Default.hlsl with normals transformed by the inverse transpose.
//
// Tangents transform like points (t' = t A) but normals must stay perpendicular to them:
// from t n^T = 0 follows (t A)(n (A^-1)^T)^T = 0, so n' = n (A^-1)^T (the seed notes'
// derivation).  The application uploads gWorldInvTranspose = transpose(inverse(gWorld)) with
// the translation row cleared first; only its upper-left 3x3 block is used, which for an
// affine world matrix is the inverse transpose of gWorld's 3x3 block either way.  This stays
// correct under non-uniform scaling, where Default.hlsl's mul(n, (float3x3)gWorld) does not.
//
// Default.hlsl's INVERSE_TRANSPOSE_NORMALS knob adds gWorldInvTranspose to cbPerObject
// (after gWorld) and uses it in VS; everything else is Default.hlsl's.
//=============================================================================

#ifndef INVERSE_TRANSPOSE_NORMALS
    #define INVERSE_TRANSPOSE_NORMALS 1
#endif

#include "Default.hlsl"
