// ARGS: -E main -T ps_5_0
#line 100 "renamed.hlsl"
float4 main() : SV_Target
{
    return gMissing;
}
