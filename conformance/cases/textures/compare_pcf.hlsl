// description = "SampleCmpLevelZero (PCF: compare, then filter; 22.4.19/22.4.20) on a D32_FLOAT Texture2D with LESS_EQUAL and GREATER, BORDER and WRAP"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 8
// range = [-1.0, 2.0]
// [inputs.ref]
// gen = "uniform"
// range = [0.0, 1.0]
// [textures.gShadow]
// format = "D32_FLOAT"
// size = [8, 8]
// levels = 1
// [samplers.sLe]
// Filter = "COMPARISON_MIN_MAG_LINEAR_MIP_POINT"
// AddressU = "BORDER"
// AddressV = "BORDER"
// ComparisonFunc = "LESS_EQUAL"
// BorderColor = [0.5, 0.0, 0.0, 0.0]
// [samplers.sGt]
// Filter = "COMPARISON_MIN_MAG_MIP_POINT"
// AddressU = "WRAP"
// AddressV = "WRAP"
// ComparisonFunc = "GREATER"
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.00391"
// source = "2 linear axes x 2^-9 x spread 1 (comparison results are 0 or 1; D3D11.3 7.18.16.1)"
Texture2D gShadow : register(t0);
SamplerComparisonState sLe : register(s0);
SamplerComparisonState sGt : register(s1);

void F(float2 uv, float ref, out float le, out float gt)
{
    le = gShadow.SampleCmpLevelZero(sLe, uv, ref);
    gt = gShadow.SampleCmpLevelZero(sGt, uv, ref);
}
