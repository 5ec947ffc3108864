// ARGS: -E main -T ps_5_0
// Bitwise and shift assignment operators on int and uint.
float4 main() : SV_Target
{
    uint u = 0xF0u;
    u &= 0x3Cu;
    u |= 1u;
    u ^= 0xFFu;
    u <<= 2;
    u >>= 1;
    int i = -8;
    i >>= 1;
    i <<= 3;
    return float4(u, i, 0.0f, 1.0f);
}
