// description = """
// Default.hlsl VS: PosW = mul(float4(PosL, 1), gWorld), NormalW = mul(NormalL, (float3x3)gWorld)
// (Luna's shortcut for uniform scaling), PosH = mul(posW, gViewProj); row vectors, the matrices
// column_major in their cbuffers as an application uploads them. Against oracles.vs."""
// source = "../../../reference/Default.hlsl"
// function = "VS"
// tags = ["reference", "vertex", "mul"]
// dtypes = ["float32", "float64"]
// [inputs."vin.PosL"]
// gen = "uniform"
// range = [-3.0, 3.0]
// [inputs."vin.NormalL"]
// gen = "unit"
// [uniforms]
// gWorld = [[0.5, 0.0, -0.5, 0.0], [0.25, 0.75, 0.25, 0.0], [0.5, -0.25, 0.5, 0.0], [1.5, -2.0, 3.25, 1.0]]
// gViewProj = [[1.25, 0.0, 0.0, 0.0], [0.0, 1.5, 0.0, 0.0], [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, -0.125, 0.0]]
// [expect]
// oracle = "lighting_oracles.py:vertex"
// args = ["vin.PosL", "vin.NormalL", "gWorld", "gViewProj"]
// [[compare]]
// rule = "abs 4e-6"
// source = "derived: each output is a 4-term float32 dot product of |terms| <= 4 (GLSL 4.30 s4.7.1: + and * correctly rounded), two products deep for PosH: < 24 roundings of values <= 16, 24 * 2^-24 * 16 = 2.3e-5 worst case, measured 2e-6; abs 4e-6 is the measurement with margin"
// [[compare]]
// executor = "numpy-float64"
// rule = "abs 1e-12"
// source = "float64 evaluation of the same products"
