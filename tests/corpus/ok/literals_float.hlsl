// ARGS: -E main -T ps_5_0
// Float literals: forms with and without exponent, f/F, h/H and l/L suffixes.
float4 main() : SV_Target
{
    float a = 1.5f;
    float b = .25;
    float c = 3.;
    float d = 1e3f;
    float e = 2.5E-2F;
    half h = 0.5h;
    double l = 1.0l;
    float g = 6.0;
    return float4(a + b, c + d, e + h, (float)l + g);
}
