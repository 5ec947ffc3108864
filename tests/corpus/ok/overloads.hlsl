// ARGS: -E main -T ps_5_0
// Overloads by parameter type and count; exact matches win over conversions.
float Pick(float x) { return x; }
float Pick(int x) { return x + 100.0f; }
float Pick(float3 v) { return v.x + v.y + v.z; }
float Pick(float a, float b) { return a * b; }

float4 main() : SV_Target
{
    float a = Pick(1.0f);
    float b = Pick(2);
    float c = Pick(float3(1.0f, 2.0f, 3.0f));
    float d = Pick(2.0f, 3.0f);
    return float4(a, b, c, d);
}
