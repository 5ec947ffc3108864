// ARGS: -E main -T ps_5_0
// Functions taking and returning structs; struct assignment copies.
struct Pair
{
    float first;
    float second;
};

Pair MakePair(float a, float b)
{
    Pair p;
    p.first = a;
    p.second = b;
    return p;
}

Pair Swap(Pair p)
{
    return MakePair(p.second, p.first);
}

float4 main() : SV_Target
{
    Pair p = MakePair(1.0f, 2.0f);
    Pair q = Swap(p);
    p = q;
    return float4(p.first, p.second, q.first, 1.0f);
}
