// description = """
// CalcAttenuation with FalloffEnd = 1e30 (a light of unbounded range): the quotient is 1 to float32 precision"""
// source = "../../../reference/LightingUtil.hlsl"
// function = "CalcAttenuation"
// tags = ["hard", "attenuation"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs."d"]
// values = [0.0, 5.0, 1e+29]
// [inputs."falloffStart"]
// values = [0.0, 1.0, 0.0]
// [inputs."falloffEnd"]
// values = [1e+30, 1e+30, 1e+30]
// [expect]
// oracle = "hard_oracles.py:calc_attenuation"
// args = ["d", "falloffStart", "falloffEnd"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1 as reference/blinn_phong.hlsl: n.h carries <= 8 ULP, pow(x, m <= 256) multiplies it by m: 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 near 0"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256) (reference/blinn_phong.hlsl measured 3e-14)"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
