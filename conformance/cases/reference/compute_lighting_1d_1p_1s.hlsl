// description = """
// ComputeLighting with 1 directional, 1 point and 1 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "1", NUM_POINT_LIGHTS = "1", NUM_SPOT_LIGHTS = "1" }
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
// args = ["mat", "pos", "normal", "toEye", "gL[0]", "gL[1]", "gL[2]"]
// kwargs = { num_dir = 1, num_point = 1, num_spot = 1 }
// [uniforms]
// "gL[0].Strength" = [0.2958984375, 0.41015625, 0.677734375]
// "gL[0].FalloffStart" = 1.41015625
// "gL[0].Direction" = [0.84375, -0.355224609375, 0.40234375]
// "gL[0].FalloffEnd" = 8.6318359375
// "gL[0].Position" = [1.0537109375, 3.6904296875, -2.5830078125]
// "gL[0].SpotPower" = 14.5625
// "gL[1].Strength" = [0.1376953125, 0.53125, 0.4130859375]
// "gL[1].FalloffStart" = 1.279296875
// "gL[1].Direction" = [-0.84912109375, -0.4912109375, 0.194091796875]
// "gL[1].FalloffEnd" = 11.8046875
// "gL[1].Position" = [3.095703125, -3.0458984375, 0.7705078125]
// "gL[1].SpotPower" = 2.5625
// "gL[2].Strength" = [0.3623046875, 0.8056640625, 0.990234375]
// "gL[2].FalloffStart" = 1.107421875
// "gL[2].Direction" = [0.514404296875, -0.367919921875, -0.774658203125]
// "gL[2].FalloffEnd" = 7.09765625
// "gL[2].Position" = [1.3564453125, -1.560546875, -0.12109375]
// "gL[2].SpotPower" = 23.0625
// "gL[3].Strength" = [0.47265625, 0.5126953125, 0.3408203125]
// "gL[3].FalloffStart" = 2.8681640625
// "gL[3].Direction" = [0.4619140625, -0.85205078125, 0.246337890625]
// "gL[3].FalloffEnd" = 10.587890625
// "gL[3].Position" = [2.0498046875, -0.9677734375, 0.896484375]
// "gL[3].SpotPower" = 9.0
// "gL[4].Strength" = [0.80078125, 0.978515625, 0.671875]
// "gL[4].FalloffStart" = 0.705078125
// "gL[4].Direction" = [0.140869140625, -0.67431640625, 0.724853515625]
// "gL[4].FalloffEnd" = 9.130859375
// "gL[4].Position" = [-0.59765625, -1.4599609375, 3.0595703125]
// "gL[4].SpotPower" = 25.3125
// "gL[5].Strength" = [0.7041015625, 0.619140625, 0.1865234375]
// "gL[5].FalloffStart" = 0.9150390625
// "gL[5].Direction" = [-0.46435546875, -0.658935546875, -0.591796875]
// "gL[5].FalloffEnd" = 9.4228515625
// "gL[5].Position" = [1.6220703125, -2.39453125, -1.6953125]
// "gL[5].SpotPower" = 27.4375
// "gL[6].Strength" = [0.3134765625, 0.43359375, 0.3544921875]
// "gL[6].FalloffStart" = 1.2919921875
// "gL[6].Direction" = [-0.70556640625, -0.4345703125, -0.559814453125]
// "gL[6].FalloffEnd" = 6.830078125
// "gL[6].Position" = [-0.5029296875, -1.76171875, -1.099609375]
// "gL[6].SpotPower" = 19.4375
// "gL[7].Strength" = [0.27734375, 0.6181640625, 0.9208984375]
// "gL[7].FalloffStart" = 2.53125
// "gL[7].Direction" = [-0.809326171875, -0.450927734375, -0.376220703125]
// "gL[7].FalloffEnd" = 9.6884765625
// "gL[7].Position" = [-0.5234375, -1.8095703125, 2.5888671875]
// "gL[7].SpotPower" = 13.4375
// "gL[8].Strength" = [0.6025390625, 0.6005859375, 0.947265625]
// "gL[8].FalloffStart" = 2.31640625
// "gL[8].Direction" = [0.1142578125, -0.501708984375, -0.857421875]
// "gL[8].FalloffEnd" = 8.837890625
// "gL[8].Position" = [-3.154296875, 3.18359375, 1.330078125]
// "gL[8].SpotPower" = 4.0625
// "gL[9].Strength" = [0.6796875, 0.9306640625, 0.234375]
// "gL[9].FalloffStart" = 1.826171875
// "gL[9].Direction" = [-0.150634765625, -0.807373046875, -0.5703125]
// "gL[9].FalloffEnd" = 6.6357421875
// "gL[9].Position" = [2.173828125, -0.8525390625, -1.7119140625]
// "gL[9].SpotPower" = 2.8125
// "gL[10].Strength" = [0.3310546875, 0.40234375, 0.484375]
// "gL[10].FalloffStart" = 2.8505859375
// "gL[10].Direction" = [-0.733642578125, -0.357666015625, 0.577880859375]
// "gL[10].FalloffEnd" = 9.79296875
// "gL[10].Position" = [1.212890625, -1.392578125, -2.7587890625]
// "gL[10].SpotPower" = 11.375
// "gL[11].Strength" = [0.3603515625, 0.259765625, 0.109375]
// "gL[11].FalloffStart" = 2.5888671875
// "gL[11].Direction" = [0.11669921875, -0.98681640625, 0.1123046875]
// "gL[11].FalloffEnd" = 11.001953125
// "gL[11].Position" = [2.669921875, 1.43359375, 3.025390625]
// "gL[11].SpotPower" = 28.9375
// "gL[12].Strength" = [0.1953125, 0.798828125, 0.7255859375]
// "gL[12].FalloffStart" = 1.2158203125
// "gL[12].Direction" = [-0.693359375, -0.42041015625, -0.58544921875]
// "gL[12].FalloffEnd" = 10.7919921875
// "gL[12].Position" = [0.4755859375, -3.3681640625, 3.076171875]
// "gL[12].SpotPower" = 2.3125
// "gL[13].Strength" = [0.328125, 0.4921875, 0.099609375]
// "gL[13].FalloffStart" = 1.490234375
// "gL[13].Direction" = [-0.68994140625, -0.328125, 0.645263671875]
// "gL[13].FalloffEnd" = 6.7861328125
// "gL[13].Position" = [0.2216796875, -1.4755859375, -2.01171875]
// "gL[13].SpotPower" = 38.0
// "gL[14].Strength" = [0.1162109375, 0.630859375, 0.921875]
// "gL[14].FalloffStart" = 2.3935546875
// "gL[14].Direction" = [-0.270263671875, -0.745849609375, 0.60888671875]
// "gL[14].FalloffEnd" = 10.8876953125
// "gL[14].Position" = [3.642578125, -3.22265625, -0.9970703125]
// "gL[14].SpotPower" = 9.8125
// "gL[15].Strength" = [0.37109375, 0.9521484375, 0.13671875]
// "gL[15].FalloffStart" = 1.1220703125
// "gL[15].Direction" = [0.34423828125, -0.5927734375, -0.72802734375]
// "gL[15].FalloffEnd" = 8.24609375
// "gL[15].Position" = [1.9833984375, -2.7763671875, -0.7978515625]
// "gL[15].SpotPower" = 43.6875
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
