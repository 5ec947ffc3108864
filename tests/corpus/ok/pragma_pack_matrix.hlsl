// ARGS: -E main -T vs_5_0
// #pragma pack_matrix changes the default packing of the matrices declared after it.
cbuffer cbBefore : register(b0)
{
    float4x4 gA;
};

#pragma pack_matrix(row_major)

cbuffer cbAfter : register(b1)
{
    float4x4 gB;
    column_major float4x4 gC;
};

#pragma pack_matrix(column_major)

cbuffer cbLast : register(b2)
{
    float4x4 gD;
};

float4 main(float4 p : POSITION) : SV_POSITION
{
    return mul(mul(mul(mul(p, gA), gB), gC), gD);
}
