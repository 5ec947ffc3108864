// ARGS: -E main -T ps_5_0
struct Pair
{
    float a;
    float b;
};

float4 main() : SV_Target
{
    Pair p = (Pair)0;
    return p;
}
