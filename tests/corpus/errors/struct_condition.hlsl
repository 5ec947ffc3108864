// ARGS: -E main -T ps_5_0
struct Flags
{
    int mask;
};

float4 main() : SV_Target
{
    Flags f = (Flags)0;
    if (f)
        return 1.0f;
    return 0.0f;
}
