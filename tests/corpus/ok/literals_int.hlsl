// ARGS: -E main -T ps_5_0
// Integer literals: decimal, hexadecimal, unsigned suffix, negative.
float4 main() : SV_Target
{
    int a = 42;
    int b = 0x1F;
    uint c = 0xFFFFFFFFu;
    uint d = 7u;
    int e = -15;
    int f = 0;
    return float4(a + b, c, d, e + f);
}
