// ARGS: -E main -T ps_5_0
// Scalars splat to vectors and matrices: initialisation, return, operands, arguments.
float3 Grey()
{
    return 0.5f;
}

float4 main() : SV_Target
{
    float3 c = 0;
    float3 g = Grey();
    float4 v = g.x;
    float2x2 m = 1.0f;
    float3 w = c + 2.0f;
    float4 q = v * 3;
    return q + float4(w, m[1][0]);
}
