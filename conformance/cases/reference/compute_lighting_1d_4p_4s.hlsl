// description = """
// ComputeLighting with 1 directional, 4 point and 4 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "1", NUM_POINT_LIGHTS = "4", NUM_SPOT_LIGHTS = "4" }
// tags = ["reference", "lighting", "compute_lighting"]
// lanes = 192
// dtypes = ["float32", "float64"]
// [inputs."mat.DiffuseAlbedo"]
// gen = "uniform"
// range = [0.0, 1.0]
// [inputs."mat.FresnelR0"]
// gen = "uniform"
// range = [0.02, 0.2]
// [inputs."mat.Shininess"]
// gen = "uniform"
// range = [0.05, 0.95]
// [inputs.pos]
// gen = "uniform"
// range = [-5.0, 5.0]
// [inputs.normal]
// gen = "unit"
// [inputs.toEye]
// gen = "unit"
// [expect]
// oracle = "lighting_oracles.py:lighting"
// args = ["mat", "pos", "normal", "toEye", "gL[0]", "gL[1]", "gL[2]", "gL[3]", "gL[4]", "gL[5]", "gL[6]", "gL[7]", "gL[8]"]
// kwargs = { num_dir = 1, num_point = 4, num_spot = 4 }
// [uniforms]
// "gL[0].Strength" = [0.5595703125, 0.533203125, 0.880859375]
// "gL[0].FalloffStart" = 1.7177734375
// "gL[0].Direction" = [0.12451171875, -0.984130859375, -0.127197265625]
// "gL[0].FalloffEnd" = 6.0322265625
// "gL[0].Position" = [-1.3037109375, -2.2041015625, -1.0078125]
// "gL[0].SpotPower" = 5.5625
// "gL[1].Strength" = [0.755859375, 0.9423828125, 0.8134765625]
// "gL[1].FalloffStart" = 1.98828125
// "gL[1].Direction" = [0.12451171875, -0.73388671875, 0.667724609375]
// "gL[1].FalloffEnd" = 10.263671875
// "gL[1].Position" = [-3.283203125, -0.2890625, 0.4287109375]
// "gL[1].SpotPower" = 33.0
// "gL[2].Strength" = [0.3896484375, 0.427734375, 0.6435546875]
// "gL[2].FalloffStart" = 1.345703125
// "gL[2].Direction" = [-0.500732421875, -0.765869140625, -0.4033203125]
// "gL[2].FalloffEnd" = 9.71875
// "gL[2].Position" = [1.384765625, -1.892578125, -2.6474609375]
// "gL[2].SpotPower" = 7.125
// "gL[3].Strength" = [0.51171875, 0.1044921875, 0.9853515625]
// "gL[3].FalloffStart" = 2.384765625
// "gL[3].Direction" = [-0.096923828125, -0.978515625, 0.181396484375]
// "gL[3].FalloffEnd" = 10.0322265625
// "gL[3].Position" = [2.74609375, -1.8935546875, -3.560546875]
// "gL[3].SpotPower" = 40.625
// "gL[4].Strength" = [0.3466796875, 0.5791015625, 0.576171875]
// "gL[4].FalloffStart" = 1.43359375
// "gL[4].Direction" = [0.919921875, -0.32666015625, 0.217041015625]
// "gL[4].FalloffEnd" = 6.6982421875
// "gL[4].Position" = [1.755859375, -3.4521484375, -3.0537109375]
// "gL[4].SpotPower" = 41.625
// "gL[5].Strength" = [0.3359375, 0.40234375, 0.3623046875]
// "gL[5].FalloffStart" = 2.34375
// "gL[5].Direction" = [0.09228515625, -0.977294921875, -0.19091796875]
// "gL[5].FalloffEnd" = 6.4775390625
// "gL[5].Position" = [2.275390625, 0.306640625, 1.1787109375]
// "gL[5].SpotPower" = 47.875
// "gL[6].Strength" = [0.4384765625, 0.9296875, 0.482421875]
// "gL[6].FalloffStart" = 1.61328125
// "gL[6].Direction" = [0.603515625, -0.619384765625, 0.502197265625]
// "gL[6].FalloffEnd" = 8.4990234375
// "gL[6].Position" = [-3.02734375, -0.9013671875, 2.978515625]
// "gL[6].SpotPower" = 38.5
// "gL[7].Strength" = [0.5615234375, 0.685546875, 0.6689453125]
// "gL[7].FalloffStart" = 2.6787109375
// "gL[7].Direction" = [-0.2587890625, -0.25439453125, 0.931884765625]
// "gL[7].FalloffEnd" = 10.140625
// "gL[7].Position" = [-0.0029296875, 0.8759765625, -0.0673828125]
// "gL[7].SpotPower" = 34.8125
// "gL[8].Strength" = [0.3515625, 0.5810546875, 0.818359375]
// "gL[8].FalloffStart" = 1.779296875
// "gL[8].Direction" = [0.104736328125, -0.3447265625, 0.932861328125]
// "gL[8].FalloffEnd" = 9.3486328125
// "gL[8].Position" = [-0.7939453125, 0.84375, -2.8408203125]
// "gL[8].SpotPower" = 16.125
// "gL[9].Strength" = [0.3232421875, 0.5712890625, 0.3046875]
// "gL[9].FalloffStart" = 0.654296875
// "gL[9].Direction" = [-0.72412109375, -0.39306640625, 0.566650390625]
// "gL[9].FalloffEnd" = 10.47265625
// "gL[9].Position" = [0.287109375, -1.166015625, 1.2001953125]
// "gL[9].SpotPower" = 26.5
// "gL[10].Strength" = [0.64453125, 0.1083984375, 0.1416015625]
// "gL[10].FalloffStart" = 0.5302734375
// "gL[10].Direction" = [0.11328125, -0.299072265625, 0.947509765625]
// "gL[10].FalloffEnd" = 6.8349609375
// "gL[10].Position" = [2.306640625, -1.8544921875, -2.9521484375]
// "gL[10].SpotPower" = 22.25
// "gL[11].Strength" = [0.1591796875, 0.921875, 0.7119140625]
// "gL[11].FalloffStart" = 1.685546875
// "gL[11].Direction" = [0.13720703125, -0.958984375, -0.24755859375]
// "gL[11].FalloffEnd" = 7.576171875
// "gL[11].Position" = [-3.16015625, 3.9443359375, -3.6630859375]
// "gL[11].SpotPower" = 22.25
// "gL[12].Strength" = [0.4892578125, 0.2216796875, 0.6591796875]
// "gL[12].FalloffStart" = 2.7421875
// "gL[12].Direction" = [0.298828125, -0.59619140625, -0.7451171875]
// "gL[12].FalloffEnd" = 7.3076171875
// "gL[12].Position" = [2.3408203125, -0.1083984375, 2.3212890625]
// "gL[12].SpotPower" = 10.8125
// "gL[13].Strength" = [0.703125, 0.595703125, 0.3125]
// "gL[13].FalloffStart" = 2.2265625
// "gL[13].Direction" = [-0.191650390625, -0.89404296875, 0.4052734375]
// "gL[13].FalloffEnd" = 7.3662109375
// "gL[13].Position" = [-2.701171875, 1.8671875, -3.2255859375]
// "gL[13].SpotPower" = 26.375
// "gL[14].Strength" = [0.642578125, 0.7109375, 0.1435546875]
// "gL[14].FalloffStart" = 0.5244140625
// "gL[14].Direction" = [-0.366455078125, -0.3955078125, 0.84228515625]
// "gL[14].FalloffEnd" = 8.9296875
// "gL[14].Position" = [2.5390625, 2.447265625, 1.86328125]
// "gL[14].SpotPower" = 31.875
// "gL[15].Strength" = [0.8408203125, 0.7099609375, 0.4501953125]
// "gL[15].FalloffStart" = 2.6396484375
// "gL[15].Direction" = [-0.602783203125, -0.77783203125, 0.178466796875]
// "gL[15].FalloffEnd" = 9.5986328125
// "gL[15].Position" = [2.0087890625, 2.5517578125, 3.001953125]
// "gL[15].SpotPower" = 36.625
// [[compare]]
// rule = "rel 2e-4 or abs 2e-6"
// source = "derived from GLSL 4.30 s4.7.1: n.h carries <= 8 ULP (normalize inherits inversesqrt 2 ULP, dot and add 0.5 ULP each), pow(x, m) multiplies that relative error by m <= 256 and adds its own exp2/log2 bound; 256 * 8 * 2^-24 = 1.2e-4, margin to 2e-4; abs 2e-6 for values near 0 (colour magnitude <= 4, a few float32 roundings)"
// [[compare]]
// executor = "numpy-float64"
// rule = "rel 1e-12 or abs 1e-13"
// source = "float64 evaluation of the same formulas: a few dozen roundings of 2^-53 amplified by pow(x, m <= 256): measured worst 3e-14"

#include "../../../reference/LightingUtil.hlsl"

cbuffer cbLights : register(b0)
{
    Light gL[MaxLights];
};

float4 Lit(Material mat, float3 pos, float3 normal, float3 toEye)
{
    return ComputeLighting(gL, mat, pos, normal, toEye, float3(1.0f, 0.75f, 0.5f));
}
