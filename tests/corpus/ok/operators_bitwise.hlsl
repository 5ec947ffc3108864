// ARGS: -E main -T ps_5_0
// Bitwise & | ^ ~ and shifts on int and uint (vectors too).
cbuffer cb : register(b0)
{
    uint gU;
    int gI;
    uint2 gV;
};

float4 main() : SV_Target
{
    uint a = (gU & 0xFFu) | (gU ^ 3u);
    uint b = ~gU;
    uint c = gU << 4;
    int d = gI >> 2;
    uint2 e = gV & 1u;
    uint2 f = gV << 1u;
    return float4(a, b, c + e.x + f.y, d);
}
