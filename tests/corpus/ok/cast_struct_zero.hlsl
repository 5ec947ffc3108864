// ARGS: -E main -T vs_5_0
// (VertexOut)0 zero-fills a struct, as Luna's vertex shaders start.
struct VertexOut
{
    float4 PosH : SV_POSITION;
    float3 NormalW : NORMAL;
    float2 TexC : TEXCOORD;
};

VertexOut main(float3 posL : POSITION)
{
    VertexOut vout = (VertexOut)0;
    VertexOut other = (VertexOut)0.0f;
    vout.PosH = float4(posL, 1.0f);
    vout.TexC = other.TexC;
    return vout;
}
