// Written for hlslc's corpus-runner test (not public code).
[numthreads(4, 1, 1)]
void CS(uint3 id : SV_DispatchThreadID) { uint x = id.x * 2u; }
