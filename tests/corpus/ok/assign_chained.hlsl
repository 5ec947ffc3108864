// ARGS: -E main -T ps_5_0
// An assignment is an expression: chained and nested assignments.
float4 main() : SV_Target
{
    float a, b, c;
    a = b = c = 0.5f;
    float d = (a += 1.0f) * 2.0f;
    return float4(a, b, c, d);
}
