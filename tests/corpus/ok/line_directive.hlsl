// ARGS: -E main -T ps_5_0
// #line changes the reported line (and file); the program is otherwise ordinary.
#line 100 "renamed.hlsl"
float4 main() : SV_Target
{
    return float4(1.0f, 0.0f, 0.0f, 1.0f);
}
