// description = """
// CalcAttenuation with FalloffStart == FalloffEnd: (end - d) / 0 -- 0/0 (NaN, then saturate 0) at d = end, +-inf elsewhere (llvmpipe returns 0 for x / 0); --stable: the limit of the linear falloff, 1 before the edge, 0 at and after it"""
// source = "../../../reference/LightingUtil.hlsl"
// function = "CalcAttenuation"
// tags = ["hard", "attenuation"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs."d"]
// values = [5.0, 4.0, 6.0, 0.0]
// [inputs."falloffStart"]
// values = [5.0, 5.0, 5.0, 0.0]
// [inputs."falloffEnd"]
// values = [5.0, 5.0, 5.0, 0.0]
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
