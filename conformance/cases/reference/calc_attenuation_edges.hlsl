// description = """
// CalcAttenuation = saturate((end - d) / (end - start)) at its edges: 1 at and before
// FalloffStart, 0 at and after FalloffEnd, exactly 0.5 half way; with start == end the
// quotient is +inf (d < end), NaN (d == end: 0/0) or -inf (d > end), which D3D's saturate maps
// to 1, 0 (saturate(NaN) = 0) and 0."""
// source = "../../../reference/LightingUtil.hlsl"
// function = "CalcAttenuation"
// tags = ["reference", "attenuation", "edge"]
// dtypes = ["float32", "float64"]
// [inputs.d]
// values = [0.0, 2.0, 5.0, 8.0, 9.0, 6.0, 6.0, 6.0, 3.0]
// [inputs.falloffStart]
// values = [2.0, 2.0, 2.0, 2.0, 2.0, 6.0, 6.0, 5.0, 6.0]
// [inputs.falloffEnd]
// values = [8.0, 8.0, 8.0, 8.0, 8.0, 7.0, 6.0, 5.0, 6.0]
// [expect.values]
// return = [1.0, 1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]
// [[compare]]
// rule = "exact"
// source = "every quotient here is exact in binary floating point (3/6 = 0.5, 6/6 = 1, +-inf, NaN); saturate is exact"
