//=============================================================================
// PerVertex.hlsl -- per-vertex (Gouraud) lighting, the seed notes' alternative to per-pixel.
//
// The vertex shader evaluates the whole lighting model once per vertex and the rasterizer
// interpolates the resulting colour; the pixel shader only passes it on.  Cheaper when
// triangles cover many pixels, but highlights smaller than a triangle are lost or smeared.
// Same cbuffers, lights and model as Default.hlsl, so the two can be compared directly.
//=============================================================================

cbuffer cbPerObject : register(b0)
{
    float4x4 gWorld;
};

#include "Common.hlsli"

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
