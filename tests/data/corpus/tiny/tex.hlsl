// Written for hlslc's corpus-runner test (not public code): a texture makes it not resource-free.
Texture2D gMap : register(t0);
SamplerState gSam : register(s0);
float4 PS(float2 uv : TEXCOORD) : SV_Target { return gMap.Sample(gSam, uv); }
