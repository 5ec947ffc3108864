// ARGS: -E main -T ps_5_0
// Intrinsics on integer arguments: abs, min, max, clamp keep int; sqrt converts to float.
cbuffer cb : register(b0)
{
    int gI;
    int3 gV;
};

float4 main() : SV_Target
{
    int a = abs(gI);
    int3 b = max(gV, 0);
    int c = clamp(gI, -2, 2);
    int m = min(gI, 5);
    float s = sqrt(gI);
    return float4(a + c + m, b.x, b.y, s);
}
