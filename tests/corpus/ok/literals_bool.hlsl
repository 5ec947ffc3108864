// ARGS: -E main -T ps_5_0
// true and false, in conditions, logic and arithmetic.
float4 main() : SV_Target
{
    bool t = true;
    bool f = false;
    bool both = t && f;
    bool either = t || f;
    float x = t ? 1.0f : 0.0f;
    return float4(x, both, either, !f);
}
