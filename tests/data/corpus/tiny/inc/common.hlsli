// Written for hlslc's corpus-runner test (not public code).
cbuffer cbFrame : register(b0)
{
    float4x4 gViewProj;
    float4 gTint;
};

float3 Shade(float3 n) { return saturate(n * 0.5f + 0.5f); }
