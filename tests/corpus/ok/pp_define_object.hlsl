// ARGS: -E main -T ps_5_0
// Object-like macros, one defined in terms of another.
#define SCALE 2.0f
#define OFFSET (SCALE + 1.0f)
#define WHITE float4(1.0f, 1.0f, 1.0f, 1.0f)

float4 main() : SV_Target
{
    return WHITE * SCALE + OFFSET;
}
