// description = """
// FresnelExact.hlsl PS (the exact unpolarized Fresnel equations in place of Schlick's),
// three directional lights, against oracles.ps(fresnel_exact_=True)."""
// source = "../../../reference/FresnelExact.hlsl"
// function = "PS"
// profile = "ps_5_0"
// defines = { NUM_DIR_LIGHTS = "3", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "0" }
// tags = ["reference", "pixel"]
// lanes = 256
// dtypes = ["float32", "float64"]
// [inputs."pin.PosH"]
// gen = "uniform"
// range = [0.0, 1.0]
// [inputs."pin.PosW"]
// gen = "uniform"
// range = [-6.0, 6.0]
// [inputs."pin.NormalW"]
// gen = "uniform"
// range = [-1.0, 1.0]
// [expect]
// oracle = "lighting_oracles.py:pixel"
// args = ["pin.PosW", "pin.NormalW", "gEyePosW", "gAmbientLight", "gDiffuseAlbedo", "gFresnelR0", "gRoughness", "gLights[0]", "gLights[1]", "gLights[2]"]
// kwargs = { num_dir = 3, num_point = 0, num_spot = 0, fresnel_exact_ = true }
// [uniforms]
// gEyePosW = [0.4912109375, 5.0, -9.0]
// gAmbientLight = [0.25, 0.25, 0.375, 1.0]
// gDiffuseAlbedo = [0.75, 0.625, 0.5, 1.0]
// gFresnelR0 = [0.0625, 0.0625, 0.0625]
// gRoughness = 0.25
// "gLights[0].Strength" = [0.767578125, 0.8154296875, 0.9482421875]
// "gLights[0].FalloffStart" = 2.349609375
// "gLights[0].Direction" = [-0.80810546875, -0.25830078125, -0.529541015625]
// "gLights[0].FalloffEnd" = 9.2626953125
// "gLights[0].Position" = [0.591796875, -3.8955078125, -2.2666015625]
// "gLights[0].SpotPower" = 14.875
// "gLights[1].Strength" = [0.9248046875, 0.7890625, 0.2431640625]
// "gLights[1].FalloffStart" = 2.4931640625
// "gLights[1].Direction" = [-0.486083984375, -0.33544921875, -0.806884765625]
// "gLights[1].FalloffEnd" = 6.8740234375
// "gLights[1].Position" = [-3.478515625, -1.5888671875, 0.8251953125]
// "gLights[1].SpotPower" = 2.125
// "gLights[2].Strength" = [0.7099609375, 0.404296875, 0.37890625]
// "gLights[2].FalloffStart" = 2.5458984375
// "gLights[2].Direction" = [-0.103515625, -0.989501953125, -0.100830078125]
// "gLights[2].FalloffEnd" = 10.2275390625
// "gLights[2].Position" = [-3.5439453125, 3.80078125, -3.8173828125]
// "gLights[2].SpotPower" = 36.5
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"
