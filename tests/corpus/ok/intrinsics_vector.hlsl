// ARGS: -E main -T ps_5_0
// Geometric intrinsics: dot, cross, length, distance, normalize, reflect, refract, lerp.
cbuffer cb : register(b0)
{
    float3 gA;
    float3 gB;
    float gT;
};

float4 main() : SV_Target
{
    float d = dot(gA, gB);
    float3 c = cross(gA, gB);
    float l = length(gA) + distance(gA, gB);
    float3 n = normalize(gA);
    float3 r = reflect(-n, gB);
    float3 t = refract(n, gB, 0.66f);
    float3 m = lerp(gA, gB, gT);
    float3 m3 = lerp(gA, gB, float3(0.1f, 0.5f, 0.9f));
    return float4(c + r + t + m + m3, d + l);
}
