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
