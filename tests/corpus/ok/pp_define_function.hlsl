// ARGS: -E main -T ps_5_0
// Function-like macros: arguments, nesting, parenthesised arguments, stringless use.
#define SQR(x) ((x) * (x))
#define MAD(a, b, c) ((a) * (b) + (c))
#define LERP3(a, b, t) MAD((b) - (a), t, a)

float4 main() : SV_Target
{
    float a = SQR(1.0f + 2.0f);
    float b = MAD(a, 2.0f, SQR(0.5f));
    float3 c = LERP3(float3(0.0f, 0.0f, 0.0f), float3(1.0f, 2.0f, 3.0f), 0.5f);
    return float4(c, a + b);
}
