// description = """
// FresnelExact at R0 = 1 (a perfect mirror, in one or all channels): n = (1 + 1) / (1 - 1) is
// infinite, and D3D's g = sqrt(n^2 - 1 + c^2) then (g - c) / (g + c) = inf / inf gives NaN at
// every angle; --stable: the division guard makes n = 2 / 2^-126 = 2^127, the scaled sqrt of
// the sum of squares keeps g = 2^127 where n^2 overflows float32, and the reflectance is its
// limit 1 (normal, oblique and grazing incidence; the other channels unchanged)"""
// source = "../../../reference/LightingUtil.hlsl"
// function = "FresnelExact"
// tags = ["hard", "fresnel"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs.R0]
// values = [[1.0, 1.0, 1.0], [1.0, 0.04, 1.0], [1.0, 1.0, 1.0], [0.04, 0.5, 1.0]]
// [inputs.normal]
// values = [[0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]]
// [inputs.lightVec]
// values = [[0.0, 1.0, 0.0], [0.0, 0.6, 0.8], [0.0, 0.0, 1.0], [0.0, 0.6, 0.8]]
// [expect]
// oracle = "hard_oracles.py:fresnel_exact_limit"
// args = ["R0", "normal", "lightVec"]
// [[compare]]
// rule = "rel 2e-5 or abs 2e-7"
// source = "the R0 = 1 channels are exactly 1 (1 - 2^-24 at worst: (g - c) / (g + c) with g = 2^127 rounds to 1); the others are FresnelExact's float32 evaluation, about twenty roundings with the GLSL 4.30 s4.7.1 bounds (sqrt 3 ULP, division 2.5 ULP) amplified at most 4x by the quotients near normal incidence: 20 * 4 * 2^-24 = 4.8e-6, margin to 2e-5"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas, a few dozen roundings of 2^-53"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
