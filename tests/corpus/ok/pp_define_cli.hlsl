// ARGS: -E main -T ps_5_0 -D NUM_LIGHTS=3 -D USE_SPECULAR
// Macros from the command line: -D NAME=VALUE and -D NAME (defined as 1).
#ifndef NUM_LIGHTS
#define NUM_LIGHTS 1
#endif

float4 main() : SV_Target
{
    float r = NUM_LIGHTS;
#if USE_SPECULAR
    r += 0.5f;
#endif
    return float4(r, 0.0f, 0.0f, 1.0f);
}
