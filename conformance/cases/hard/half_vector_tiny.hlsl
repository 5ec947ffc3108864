// description = """
// |toEye + lightVec| ~ 1e-7 (eye almost opposite the light): float32 cancels exactly (Sterbenz), |e+L|^2 ~ 1e-14 is a normal float32, so every executor is finite with or without --stable"""
// source = "../../../reference/LightingUtil.hlsl"
// function = "BlinnPhong"
// tags = ["hard", "blinn_phong"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs."lightStrength"]
// values = [[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]
// [inputs."lightVec"]
// values = [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
// [inputs."normal"]
// values = [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.7071067811865475, 0.0, 0.7071067811865475]]
// [inputs."toEye"]
// values = [[1e-07, 0.0, -1.0], [0.0, 2e-07, -1.0], [1e-07, 1e-07, -1.0]]
// [inputs."mat.DiffuseAlbedo"]
// values = [[0.5, 0.5, 0.5, 1.0], [0.5, 0.5, 0.5, 1.0], [0.5, 0.5, 0.5, 1.0]]
// [inputs."mat.FresnelR0"]
// values = [[0.04, 0.04, 0.04], [0.04, 0.04, 0.04], [0.04, 0.04, 0.04]]
// [inputs."mat.Shininess"]
// values = [0.75, 0.75, 0.75]
// [expect]
// oracle = "hard_oracles.py:blinn_phong"
// args = ["lightStrength", "lightVec", "normal", "toEye", "mat"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1 as reference/blinn_phong.hlsl: n.h carries <= 8 ULP, pow(x, m <= 256) multiplies it by m: 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 near 0"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256) (reference/blinn_phong.hlsl measured 3e-14)"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
