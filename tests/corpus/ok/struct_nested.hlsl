// ARGS: -E main -T ps_5_0
// A struct with a struct member and an array member.
struct Inner
{
    float2 uv;
};

struct Outer
{
    Inner inner;
    float weights[2];
};

float4 main() : SV_Target
{
    Outer o;
    o.inner.uv = float2(1.0f, 2.0f);
    o.weights[0] = 3.0f;
    o.weights[1] = 4.0f;
    return float4(o.inner.uv, o.weights[0], o.weights[1]);
}
