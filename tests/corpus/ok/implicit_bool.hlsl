// ARGS: -E main -T ps_5_0
// Numbers used as conditions and logic operands convert to bool; bools to numbers.
cbuffer cb : register(b0)
{
    int gFlags;
    float gF;
};

float4 main() : SV_Target
{
    float r = 0.0f;
    if (gFlags)
        r = 1.0f;
    bool b = gF;
    bool both = gFlags && gF;
    float fromBool = b + 1.0f;
    while (gFlags & 4)
    {
        break;
    }
    return float4(r, both, fromBool, !gFlags);
}
