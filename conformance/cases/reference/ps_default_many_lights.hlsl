// description = """
// Default.hlsl PS with 1 directional, 4 point and 4 spot lights: lanes in and out of each
// light's range, against oracles.ps."""
// source = "../../../reference/Default.hlsl"
// function = "PS"
// profile = "ps_5_0"
// defines = { NUM_DIR_LIGHTS = "1", NUM_POINT_LIGHTS = "4", NUM_SPOT_LIGHTS = "4" }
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
// args = ["pin.PosW", "pin.NormalW", "gEyePosW", "gAmbientLight", "gDiffuseAlbedo", "gFresnelR0", "gRoughness", "gLights[0]", "gLights[1]", "gLights[2]", "gLights[3]", "gLights[4]", "gLights[5]", "gLights[6]", "gLights[7]", "gLights[8]"]
// kwargs = { num_dir = 1, num_point = 4, num_spot = 4 }
// [uniforms]
// gEyePosW = [-0.1904296875, 5.0, -9.0]
// gAmbientLight = [0.25, 0.25, 0.375, 1.0]
// gDiffuseAlbedo = [0.75, 0.625, 0.5, 1.0]
// gFresnelR0 = [0.0625, 0.0625, 0.0625]
// gRoughness = 0.25
// "gLights[0].Strength" = [0.603515625, 0.931640625, 0.51953125]
// "gLights[0].FalloffStart" = 1.76953125
// "gLights[0].Direction" = [0.266845703125, -0.963134765625, 0.036376953125]
// "gLights[0].FalloffEnd" = 9.779296875
// "gLights[0].Position" = [2.34375, -3.2470703125, -1.5732421875]
// "gLights[0].SpotPower" = 6.1875
// "gLights[1].Strength" = [0.8291015625, 0.7236328125, 0.1376953125]
// "gLights[1].FalloffStart" = 2.955078125
// "gLights[1].Direction" = [-0.9560546875, -0.2666015625, -0.12109375]
// "gLights[1].FalloffEnd" = 11.0546875
// "gLights[1].Position" = [0.1533203125, 1.1220703125, -0.001953125]
// "gLights[1].SpotPower" = 32.5
// "gLights[2].Strength" = [0.51171875, 0.3505859375, 0.998046875]
// "gLights[2].FalloffStart" = 2.9892578125
// "gLights[2].Direction" = [0.698486328125, -0.60693359375, -0.379150390625]
// "gLights[2].FalloffEnd" = 7.3779296875
// "gLights[2].Position" = [-1.6875, -3.4384765625, 2.1298828125]
// "gLights[2].SpotPower" = 20.4375
// "gLights[3].Strength" = [0.8623046875, 0.4482421875, 0.9619140625]
// "gLights[3].FalloffStart" = 2.6181640625
// "gLights[3].Direction" = [-0.051025390625, -0.9833984375, -0.17431640625]
// "gLights[3].FalloffEnd" = 6.4384765625
// "gLights[3].Position" = [1.03515625, 2.228515625, -1.841796875]
// "gLights[3].SpotPower" = 6.0
// "gLights[4].Strength" = [0.3994140625, 0.9677734375, 0.7822265625]
// "gLights[4].FalloffStart" = 0.794921875
// "gLights[4].Direction" = [0.671630859375, -0.728759765625, 0.134033203125]
// "gLights[4].FalloffEnd" = 8.6845703125
// "gLights[4].Position" = [-2.474609375, 1.85546875, -2.9521484375]
// "gLights[4].SpotPower" = 31.625
// "gLights[5].Strength" = [0.205078125, 0.478515625, 0.2919921875]
// "gLights[5].FalloffStart" = 1.1748046875
// "gLights[5].Direction" = [0.78076171875, -0.5869140625, -0.214599609375]
// "gLights[5].FalloffEnd" = 11.1259765625
// "gLights[5].Position" = [1.134765625, -3.197265625, 3.9140625]
// "gLights[5].SpotPower" = 11.8125
// "gLights[6].Strength" = [0.33203125, 0.7958984375, 0.396484375]
// "gLights[6].FalloffStart" = 1.2412109375
// "gLights[6].Direction" = [-0.779052734375, -0.49169921875, -0.388916015625]
// "gLights[6].FalloffEnd" = 8.7197265625
// "gLights[6].Position" = [3.6728515625, -0.1298828125, 0.5966796875]
// "gLights[6].SpotPower" = 41.875
// "gLights[7].Strength" = [0.2646484375, 0.23828125, 0.91796875]
// "gLights[7].FalloffStart" = 2.544921875
// "gLights[7].Direction" = [-0.53857421875, -0.6669921875, 0.514892578125]
// "gLights[7].FalloffEnd" = 11.642578125
// "gLights[7].Position" = [-2.427734375, 3.6015625, 3.0576171875]
// "gLights[7].SpotPower" = 29.75
// "gLights[8].Strength" = [0.4794921875, 0.193359375, 0.134765625]
// "gLights[8].FalloffStart" = 2.90625
// "gLights[8].Direction" = [-0.571044921875, -0.626220703125, -0.530517578125]
// "gLights[8].FalloffEnd" = 10.9423828125
// "gLights[8].Position" = [0.771484375, -1.65234375, -2.5966796875]
// "gLights[8].SpotPower" = 35.125
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"
