// ARGS: -E main -T ps_5_0
// C precedence and associativity: * before +, shifts, comparisons, & ^ |, && ||, ?:, comma-free.
cbuffer cb : register(b0)
{
    int gA;
    int gB;
    int gC;
};

float4 main() : SV_Target
{
    int x = gA + gB * gC;
    int y = gA - gB - gC;
    int z = gA << 1 + gB;
    bool w = gA < gB == gB < gC;
    int v = gA & gB ^ gC | gA;
    bool u = gA > 0 || gB > 0 && gC > 0;
    int t = gA > 0 ? gB : gC > 0 ? gC : gA;
    int s = -gA * -gB;
    return float4(x + y, z + v, w + u, t + s);
}
