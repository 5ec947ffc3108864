//=============================================================================
// gbuffer.hlsl -- the G-buffer hlslc's NumPy renderer shades (hlslc/scene/render.py).
//
// The same vertex shader and varyings as Default.hlsl (included), so the pixels and the
// interpolated PosW / NormalW are the ones Default.hlsl's PS sees on GL.  Two pixel shaders
// write them to a float32 target: the world position with the draw's index, and the
// interpolated (not yet normalized) world normal.
//=============================================================================

#include "Default.hlsl"

cbuffer cbDraw : register(b3)
{
    float gDrawIndex;  // which object covers the pixel; the clear value -1 means none
};

float4 PS_Position(VertexOut pin) : SV_Target
{
    return float4(pin.PosW, gDrawIndex);
}

float4 PS_Normal(VertexOut pin) : SV_Target
{
    return float4(pin.NormalW, 1.0f);
}

// Per-vertex lighting on NumPy: the NumPy renderer evaluates PerVertex.hlsl's VS per vertex
// and hands its colours in as a vertex attribute; GL only transforms (the same expression as
// PerVertex.hlsl's VS, so the same pixels) and interpolates them, as it interpolates the
// colour of PerVertex.hlsl on GL.
struct ColorIn
{
    float3 PosL  : POSITION;
    float4 Color : COLOR;
};

struct ColorOut
{
    float4 PosH  : SV_POSITION;
    float4 Color : COLOR;
};

ColorOut VS_Color(ColorIn vin)
{
    ColorOut vout;
    float4 posW = mul(float4(vin.PosL, 1.0f), gWorld);
    vout.PosH = mul(posW, gViewProj);
    vout.Color = vin.Color;
    return vout;
}

float4 PS_Color(ColorOut pin) : SV_Target
{
    return pin.Color;
}
