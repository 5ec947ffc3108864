// description = """
// a point light in the tangent plane (n.l = 0) and just below it: no diffuse light, finite everywhere"""
// source = "../../../reference/LightingUtil.hlsl"
// function = "ComputePointLight"
// tags = ["hard", "point_light"]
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
// values = [[2.0, 0.0, 0.0], [2.0, 0.0, -1e-06], [0.0, 3.0, 1e-06]]
// [inputs."L.SpotPower"]
// values = [8.0, 8.0, 8.0]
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
// values = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
// [expect]
// oracle = "hard_oracles.py:point"
// args = ["L", "mat", "pos", "normal", "toEye"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1 as reference/blinn_phong.hlsl: n.h carries <= 8 ULP, pow(x, m <= 256) multiplies it by m: 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 near 0"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256) (reference/blinn_phong.hlsl measured 3e-14)"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
