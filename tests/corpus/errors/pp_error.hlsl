// ARGS: -E main -T ps_5_0
#ifndef NUM_LIGHTS
#error NUM_LIGHTS must be defined
#endif
float4 main() : SV_Target
{
    return 1.0f;
}
