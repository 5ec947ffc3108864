// Written for hlslc's corpus-runner test (not public code): PS uses an undeclared name.
float4 VS(float3 p : POSITION) : SV_Position { return float4(p, 1.0f); }
float4 PS() : SV_Target { return gMissing; }
