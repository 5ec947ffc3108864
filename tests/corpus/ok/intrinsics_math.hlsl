// ARGS: -E main -T ps_5_0
// Scalar/vector math intrinsics, applied component-wise.
cbuffer cb : register(b0)
{
    float3 gX;
    float gY;
};

float4 main() : SV_Target
{
    float3 a = abs(gX) + ceil(gX) + floor(gX) + round(gX) + trunc(gX) + frac(gX);
    float3 b = sqrt(gX) + rsqrt(gX) + exp(gX) + exp2(gX) + log(gX) + log2(gX) + log10(gX);
    float3 c = sin(gX) + cos(gX) + tan(gX) + asin(gX) + acos(gX) + atan(gX);
    float d = atan2(gY, gX.x) + pow(gY, 2.0f) + fmod(gY, 3.0f);
    float3 e = sign(gX) + degrees(gX) + radians(gX);
    return float4(a + b + c + e, d);
}
