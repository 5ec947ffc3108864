// ARGS: -E main -T ps_5_0
// Prefix and postfix ++/-- as statements and as values.
float4 main() : SV_Target
{
    int i = 5;
    int a = i++;
    int b = ++i;
    int c = i--;
    int d = --i;
    float f = 1.5f;
    f++;
    --f;
    return float4(a, b, c, d + f);
}
