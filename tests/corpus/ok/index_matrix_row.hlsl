// ARGS: -E main -T ps_5_0
// M[i] is row i of a matrix (a vector of its column count); M[i][j] one element.
cbuffer cb : register(b0)
{
    float4x3 gM;
    int gRow;
};

float4 main() : SV_Target
{
    float3 r = gM[gRow];
    float e = gM[3][2];
    float4x3 m = gM;
    m[0] = float3(1.0f, 2.0f, 3.0f);
    m[1][2] = e;
    return float4(r + m[0], m[0][0] + m[1].z);
}
