// Written for hlslc's corpus-runner test (not public code).
#include "common.hlsli"

struct VSIn { float3 Pos : POSITION; float3 Normal : NORMAL; };
struct VSOut { float4 PosH : SV_Position; float3 N : NORMAL; };

VSOut VS(VSIn vin)
{
    VSOut o;
    o.PosH = mul(float4(vin.Pos, 1.0f), gViewProj);
    o.N = vin.Normal;
    return o;
}

float4 PS(VSOut pin) : SV_Target
{
    float4 c = float4(Shade(normalize(pin.N)), 1.0f) * gTint;
#ifdef HALF_BRIGHT
    c.rgb *= 0.5f;
#endif
    return c;
}
