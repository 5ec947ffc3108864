//=============================================================================
// Default.hlsl -- per-pixel (Phong-interpolated) lighting of the seed notes, Luna chapter 8.
//
// The vertex shader carries world-space position and normal to the pixel shader, which
// re-normalizes the interpolated normal and evaluates the whole lighting model per pixel.
// Matrices are row-vector style: mul(v, M).
//
// Knob: INVERSE_TRANSPOSE_NORMALS  0 (the default): normals are transformed by the world
//     matrix itself, which is only correct for rotations, translations and uniform scaling;
//     1: by gWorldInvTranspose, an extra cbPerObject member (NormalTransform.hlsl).
//=============================================================================

#ifndef INVERSE_TRANSPOSE_NORMALS
    #define INVERSE_TRANSPOSE_NORMALS 0
#endif

cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
#if INVERSE_TRANSPOSE_NORMALS
    float4x4 gWorldInvTranspose;
#endif
};

#include "Common.hlsli"

struct VertexOut
{
    float4 PosH    : SV_POSITION;
    float3 PosW    : POSITION;
    float3 NormalW : NORMAL;
};

VertexOut VS(VertexIn vin)
{
    VertexOut vout = (VertexOut)0.0f;

    float4 posW = mul(float4(vin.PosL, 1.0f), gWorld);
    vout.PosW = posW.xyz;

#if INVERSE_TRANSPOSE_NORMALS
    // The inverse transpose keeps the normal perpendicular to the transformed surface.
    vout.NormalW = mul(vin.NormalL, (float3x3)gWorldInvTranspose);
#else
    // Assumes uniform scaling; otherwise the inverse transpose of gWorld is needed.
    vout.NormalW = mul(vin.NormalL, (float3x3)gWorld);
#endif

    vout.PosH = mul(posW, gViewProj);

    return vout;
}

float4 PS(VertexOut pin) : SV_Target
{
    // Interpolation shortens the normal; bring it back to unit length.
    pin.NormalW = normalize(pin.NormalW);

    float3 toEyeW = normalize(gEyePosW - pin.PosW);

    // Indirect light, modelled as a constant.
    float4 ambient = gAmbientLight * gDiffuseAlbedo;

    const float shininess = 1.0f - gRoughness;
    Material mat = { gDiffuseAlbedo, gFresnelR0, shininess };
    float3 shadowFactor = 1.0f;
    float4 directLight = ComputeLighting(gLights, mat, pin.PosW,
                                         pin.NormalW, toEyeW, shadowFactor);

    float4 litColor = ambient + directLight;

    // The diffuse material's alpha is the surface's alpha.
    litColor.a = gDiffuseAlbedo.a;

    return litColor;
}
