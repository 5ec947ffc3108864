//=============================================================================
// PerVertex.hlsl -- per-vertex (Gouraud) lighting, the seed notes' alternative to per-pixel.
//
// The vertex shader evaluates the whole lighting model once per vertex and the rasterizer
// interpolates the resulting colour; the pixel shader only passes it on.  Cheaper when
// triangles cover many pixels, but highlights smaller than a triangle are lost or smeared.
// Same cbuffers, lights and model as Default.hlsl, so the two can be compared directly.
//=============================================================================

#ifndef NUM_DIR_LIGHTS
    #define NUM_DIR_LIGHTS 3
#endif

#ifndef NUM_POINT_LIGHTS
    #define NUM_POINT_LIGHTS 0
#endif

#ifndef NUM_SPOT_LIGHTS
    #define NUM_SPOT_LIGHTS 0
#endif

#include "LightingUtil.hlsl"

cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
};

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

struct VertexOut
{
    float4 PosH  : SV_POSITION;
    float4 Color : COLOR;
};

VertexOut VS(VertexIn vin)
{
    VertexOut vout = (VertexOut)0.0f;

    float4 posW = mul(float4(vin.PosL, 1.0f), gWorld);
    vout.PosH = mul(posW, gViewProj);

    // Assumes uniform scaling, as Default.hlsl does.
    float3 normalW = normalize(mul(vin.NormalL, (float3x3)gWorld));
    float3 toEyeW = normalize(gEyePosW - posW.xyz);

    float4 ambient = gAmbientLight * gDiffuseAlbedo;

    const float shininess = 1.0f - gRoughness;
    Material mat = { gDiffuseAlbedo, gFresnelR0, shininess };
    float3 shadowFactor = 1.0f;
    float4 directLight = ComputeLighting(gLights, mat, posW.xyz,
                                         normalW, toEyeW, shadowFactor);

    float4 litColor = ambient + directLight;
    litColor.a = gDiffuseAlbedo.a;

    vout.Color = litColor;

    return vout;
}

float4 PS(VertexOut pin) : SV_Target
{
    return pin.Color;
}
