// description = """
// Default.hlsl PS with NormalW = 0 (a degenerate interpolated normal): normalize(0) is NaN in D3D; --stable keeps it 0, leaving ambient plus a specular term without n.l"""
// source = "../../../reference/Default.hlsl"
// function = "PS"
// profile = "ps_5_0"
// defines = { NUM_DIR_LIGHTS = "1", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "0" }
// tags = ["hard", "pixel"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs."pin.PosH"]
// values = [[0.0, 0.0, 0.5, 1.0]]
// [inputs."pin.PosW"]
// values = [[0.0, 0.0, 0.0]]
// [inputs."pin.NormalW"]
// values = [[0.0, 0.0, 0.0]]
// [uniforms]
// "gEyePosW" = [0.0, 0.0, 5.0]
// "gAmbientLight" = [0.25, 0.25, 0.25, 1.0]
// "gDiffuseAlbedo" = [0.5, 0.5, 0.5, 1.0]
// "gFresnelR0" = [0.03999999910593033, 0.03999999910593033, 0.03999999910593033]
// "gRoughness" = 0.25
// "gLights[0].Strength" = [1.0, 1.0, 1.0]
// "gLights[0].FalloffStart" = 1.0
// "gLights[0].Direction" = [0.0, 0.0, -1.0]
// "gLights[0].FalloffEnd" = 10.0
// "gLights[0].Position" = [0.0, 0.0, 2.0]
// "gLights[0].SpotPower" = 8.0
// [expect]
// oracle = "hard_oracles.py:pixel"
// args = ["pin.PosW", "pin.NormalW", "gEyePosW", "gAmbientLight", "gDiffuseAlbedo", "gFresnelR0", "gRoughness", "gLights[0]"]
// kwargs = { kind = "dir" }
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1 as reference/blinn_phong.hlsl: n.h carries <= 8 ULP, pow(x, m <= 256) multiplies it by m: 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 near 0"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256) (reference/blinn_phong.hlsl measured 3e-14)"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
