// ARGS: -E main -T ps_5_0
// vector<T, N> and matrix<T, R, C> spellings of vector and matrix types.
cbuffer cb : register(b0)
{
    matrix<float, 4, 4> gM;
    vector<float, 4> gV;
};

float4 main() : SV_Target
{
    vector<float, 3> v = gV.xyz;
    vector<int, 2> i = int2(1, 2);
    return mul(gV, gM) + float4(v, i.y);
}
