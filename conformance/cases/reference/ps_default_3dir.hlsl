// description = """
// Default.hlsl PS as a function over random interpolated PosW and (unnormalized) NormalW:
// renormalize, toEye, ambient plus three directional lights, against oracles.ps."""
// source = "../../../reference/Default.hlsl"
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
// kwargs = { num_dir = 3, num_point = 0, num_spot = 0 }
// [uniforms]
// gEyePosW = [-0.705078125, 5.0, -9.0]
// gAmbientLight = [0.25, 0.25, 0.375, 1.0]
// gDiffuseAlbedo = [0.75, 0.625, 0.5, 1.0]
// gFresnelR0 = [0.0625, 0.0625, 0.0625]
// gRoughness = 0.25
// "gLights[0].Strength" = [0.2353515625, 0.685546875, 0.1650390625]
// "gLights[0].FalloffStart" = 1.83984375
// "gLights[0].Direction" = [-0.290771484375, -0.956787109375, 0.01611328125]
// "gLights[0].FalloffEnd" = 6.224609375
// "gLights[0].Position" = [-0.53125, -3.44140625, -3.2744140625]
// "gLights[0].SpotPower" = 21.5
// "gLights[1].Strength" = [0.84375, 0.2109375, 0.30078125]
// "gLights[1].FalloffStart" = 2.068359375
// "gLights[1].Direction" = [0.91357421875, -0.347412109375, -0.2109375]
// "gLights[1].FalloffEnd" = 11.857421875
// "gLights[1].Position" = [-3.626953125, 2.8681640625, -1.68359375]
// "gLights[1].SpotPower" = 8.625
// "gLights[2].Strength" = [0.2060546875, 0.3779296875, 0.8349609375]
// "gLights[2].FalloffStart" = 0.9521484375
// "gLights[2].Direction" = [0.346923828125, -0.76513671875, -0.54248046875]
// "gLights[2].FalloffEnd" = 9.2861328125
// "gLights[2].Position" = [-3.498046875, -3.5234375, -2.3525390625]
// "gLights[2].SpotPower" = 33.3125
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"
