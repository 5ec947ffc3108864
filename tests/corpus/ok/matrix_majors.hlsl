// ARGS: -E main -T vs_5_0
// row_major and column_major qualifiers on cbuffer and struct matrices.
struct Bone
{
    row_major float4x4 Transform;
    float4x4 Inverse;
};

cbuffer cb : register(b0)
{
    row_major float4x4 gRowM;
    column_major float4x4 gColM;
    float4x4 gDefaultM;
    Bone gBone;
};

float4 main(float4 p : POSITION) : SV_POSITION
{
    return mul(mul(mul(p, gRowM), gColM), gDefaultM) + mul(p, gBone.Transform);
}
