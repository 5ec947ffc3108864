// ARGS: -E main -T ps_5_0
/* A block comment
   over several lines */
float4 main() /* inline */ : SV_Target // trailing
{
    float x = 1.0f; // after a statement
    float y = /* inside an expression */ 2.0f;
    // float z = broken syntax ((( is commented out
    return float4(x, y, 0.0f, 1.0f);
}
