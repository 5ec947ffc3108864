// description = """
// BlinnPhong with Shininess in [0.9, 1] (m up to 256) and the eye near the mirror direction,
// where pow(n.h, m) amplifies rounding the most."""
// source = "../../../reference/LightingUtil.hlsl"
// function = "BlinnPhong"
// tags = ["reference", "blinn_phong"]
// dtypes = ["float32", "float64"]
// [inputs.lightStrength]
// gen = "uniform"
// range = [0.5, 1.0]
// [inputs.lightVec]
// gen = "unit"
// hemisphere = [0.0, 1.0, 0.0]
// [inputs.normal]
// gen = "const"
// value = [0.0, 1.0, 0.0]
// [inputs.toEye]
// gen = "unit"
// hemisphere = [0.0, 1.0, 0.0]
// [inputs."mat.DiffuseAlbedo"]
// gen = "uniform"
// range = [0.0, 1.0]
// [inputs."mat.FresnelR0"]
// gen = "uniform"
// range = [0.02, 0.2]
// [inputs."mat.Shininess"]
// gen = "uniform"
// range = [0.9, 1.0]
// [expect]
// oracle = "lighting_oracles.py:blinn_phong"
// args = ["lightStrength", "lightVec", "normal", "toEye", "mat"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"
