// description = "CalcAttenuation of the reference library (LightingUtil.hlsl) on ordinary ranges"
// source = "../../../reference/LightingUtil.hlsl"
// function = "CalcAttenuation"
// tags = ["reference", "attenuation"]
// [inputs.d]
// gen = "uniform"
// range = [0.0, 20.0]
// [inputs.falloffStart]
// gen = "uniform"
// range = [0.0, 5.0]
// [inputs.falloffEnd]
// gen = "uniform"
// range = [5.5, 15.0]
// [expect]
// oracle = "hlslc.reference.oracles:calc_attenuation"
// args = ["d", "falloffStart", "falloffEnd"]
// [[compare]]
// rule = "ulp 4"
// source = "GLSL 4.30 s4.7.1: two subtractions correctly rounded (0.5 ULP each) and a / b 2.5 ULP: 3.5 ULP of the quotient; saturate is exact"
