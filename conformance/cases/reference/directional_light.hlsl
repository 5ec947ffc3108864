// description = """
// ComputeDirectionalLight: Lambert's cosine (back-facing light gives only 0 * ...) times
// BlinnPhong, for random lights and materials."""
// source = "../../../reference/LightingUtil.hlsl"
// function = "ComputeDirectionalLight"
// tags = ["reference", "light", "directional"]
// dtypes = ["float32", "float64"]
// [inputs."L.Strength"]
// gen = "uniform"
// range = [0.0, 1.0]
// [inputs."L.FalloffStart"]
// gen = "uniform"
// range = [0.5, 3.0]
// [inputs."L.Direction"]
// gen = "unit"
// [inputs."L.FalloffEnd"]
// gen = "uniform"
// range = [4.0, 12.0]
// [inputs."L.Position"]
// gen = "uniform"
// range = [-5.0, 5.0]
// [inputs."L.SpotPower"]
// gen = "uniform"
// range = [1.0, 64.0]
// [inputs."mat.DiffuseAlbedo"]
// gen = "uniform"
// range = [0.0, 1.0]
// [inputs."mat.FresnelR0"]
// gen = "uniform"
// range = [0.02, 0.2]
// [inputs."mat.Shininess"]
// gen = "uniform"
// range = [0.05, 0.95]
// [inputs.normal]
// gen = "unit"
// [inputs.toEye]
// gen = "unit"
// [expect]
// oracle = "lighting_oracles.py:directional"
// args = ["L", "mat", "normal", "toEye"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"
