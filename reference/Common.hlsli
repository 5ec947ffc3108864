//=============================================================================
// Common.hlsli -- what the reference shaders share: the lighting library, the material and
// per-pass constant buffers, and the vertex input.
//
// A shader declares its own cbPerObject (register b0: the world matrix, plus whatever its
// normal transform needs) and then includes this file, so the cbuffers stay in register
// order b0, b1, b2.  The light counts NUM_DIR_LIGHTS, NUM_POINT_LIGHTS and NUM_SPOT_LIGHTS
// default in LightingUtil.hlsl (3 directional, no point or spot lights); override them with
// -D.  The layouts below are the application's upload format: every member, register and
// padding float stays as it is.
//=============================================================================

#include "LightingUtil.hlsl"

cbuffer cbMaterial : register(b1)
{
    float4 gDiffuseAlbedo;
    float3 gFresnelR0;
    float gRoughness;
    float4x4 gMatTransform;
};

cbuffer cbPass : register(b2)
{
    float4x4 gView;
    float4x4 gInvView;
    float4x4 gProj;
    float4x4 gInvProj;
    float4x4 gViewProj;
    float4x4 gInvViewProj;
    float3 gEyePosW;
    float cbPerObjectPad1;
    float2 gRenderTargetSize;
    float2 gInvRenderTargetSize;
    float gNearZ;
    float gFarZ;
    float gTotalTime;
    float gDeltaTime;
    float4 gAmbientLight;

    // [0, NUM_DIR_LIGHTS) directional, then NUM_POINT_LIGHTS point, then NUM_SPOT_LIGHTS spot.
    Light gLights[MaxLights];
};

struct VertexIn
{
    float3 PosL    : POSITION;
    float3 NormalL : NORMAL;
};
