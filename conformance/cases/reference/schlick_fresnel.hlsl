// description = """
// SchlickFresnel: R0 + (1 - R0)(1 - saturate(n.l))^5 for random unit vectors (back-facing
// ones clamp to cos 0, giving 1) and R0 in [0, 1]."""
// source = "../../../reference/LightingUtil.hlsl"
// function = "SchlickFresnel"
// tags = ["reference", "fresnel"]
// dtypes = ["float32", "float64"]
// [inputs.R0]
// gen = "uniform"
// range = [0.0, 1.0]
// [inputs.normal]
// gen = "unit"
// [inputs.lightVec]
// gen = "unit"
// [expect]
// oracle = "hlslc.reference.oracles:schlick_fresnel"
// args = ["R0", "normal", "lightVec"]
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"
