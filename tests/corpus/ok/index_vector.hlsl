// ARGS: -E main -T ps_5_0
// Indexing a vector selects a component (read and write).
cbuffer cb : register(b0)
{
    float4 gV;
    uint gK;
};

float4 main() : SV_Target
{
    float4 v = gV;
    v[0] = v[gK];
    v[3] = 1.0f;
    return v;
}
