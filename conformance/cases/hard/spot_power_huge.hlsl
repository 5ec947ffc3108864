// description = """
// SpotPower 1e7 with the point 4.7e-4 rad (spot factor ~0.33) and 0.003 rad off the axis: pow(cos, 1e7) multiplies the float32 rounding of the cosine (2^-24 relative) by 1e7, so float32 cannot do better than ~0.6 relative (docs/stability.md); float64 is exact"""
// source = "../../../reference/LightingUtil.hlsl"
// function = "ComputeSpotLight"
// tags = ["hard", "spot_light"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs."L.Strength"]
// values = [[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]
// [inputs."L.FalloffStart"]
// values = [1.0, 1.0, 1.0]
// [inputs."L.Direction"]
// values = [[0.0, 0.0, -1.0], [0.0, 0.0, -1.0], [0.0, 0.0, -1.0]]
// [inputs."L.FalloffEnd"]
// values = [10.0, 10.0, 10.0]
// [inputs."L.Position"]
// values = [[0.0, 0.0, 2.0], [0.0, 0.0, 2.0], [0.0, 0.0, 2.0]]
// [inputs."L.SpotPower"]
// values = [10000000.0, 10000000.0, 10000000.0]
// [inputs."mat.DiffuseAlbedo"]
// values = [[0.5, 0.5, 0.5, 1.0], [0.5, 0.5, 0.5, 1.0], [0.5, 0.5, 0.5, 1.0]]
// [inputs."mat.FresnelR0"]
// values = [[0.04, 0.04, 0.04], [0.04, 0.04, 0.04], [0.04, 0.04, 0.04]]
// [inputs."mat.Shininess"]
// values = [0.75, 0.75, 0.75]
// [inputs."normal"]
// values = [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
// [inputs."toEye"]
// values = [[0.0, 0.6, 0.8], [0.0, 0.6, 0.8], [0.0, 0.6, 0.8]]
// [inputs."pos"]
// values = [[0.00094, 0.0, 0.0], [0.006, 0.0, 0.0], [0.0, 0.0, 0.0]]
// [expect]
// oracle = "hard_oracles.py:spot"
// args = ["L", "mat", "pos", "normal", "toEye"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1 as reference/blinn_phong.hlsl: n.h carries <= 8 ULP, pow(x, m <= 256) multiplies it by m: 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 near 0"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256) (reference/blinn_phong.hlsl measured 3e-14)"
// [[compare]]
// executor = "numpy-float32"
// rule = "rel 1.0 or abs 1e-6"
// source = "derived: pow(c, 1e7) has relative error 1e7 * |dc/c|; a float32 cosine 1 - 4.5e-6 built from rounded inputs and 3 roundings carries up to ~6e-8, giving e^(+-0.6) = +-82%; measured 36% (docs/stability.md), bound taken as 100%"
// [[compare]]
// executor = "gl"
// rule = "rel 1.0 or abs 1e-6"
// source = "as numpy-float32: the float32 cosine's rounding times SpotPower 1e7 (GLSL 4.30 s4.7.1 bounds each operation; the spot factor is ill-conditioned)"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
