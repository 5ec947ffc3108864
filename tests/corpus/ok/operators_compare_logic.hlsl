// ARGS: -E main -T ps_5_0
// Comparisons yield bool (component-wise on vectors); && || ! on bools.
cbuffer cb : register(b0)
{
    float gA;
    float gB;
    float3 gV;
    float3 gW;
};

float4 main() : SV_Target
{
    bool lt = gA < gB;
    bool le = gA <= gB;
    bool gt = gA > gB;
    bool ge = gA >= gB;
    bool eq = gA == gB;
    bool ne = gA != gB;
    bool3 vlt = gV < gW;
    bool logic = (lt && !gt) || (eq && ne);
    return float4(logic, le || ge, vlt.x, all(vlt));
}
