// description = """
// ComputeLighting with 0 directional, 0 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting. With no
// light the result is exactly 0."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "0" }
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
// args = ["mat", "pos", "normal", "toEye"]
// kwargs = { num_dir = 0, num_point = 0, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.7998046875, 0.703125, 0.189453125]
// "gL[0].FalloffStart" = 1.3828125
// "gL[0].Direction" = [-0.064697265625, -0.26318359375, 0.962646484375]
// "gL[0].FalloffEnd" = 6.7822265625
// "gL[0].Position" = [1.3701171875, -1.0859375, -0.0888671875]
// "gL[0].SpotPower" = 11.3125
// "gL[1].Strength" = [0.69921875, 0.3046875, 0.5126953125]
// "gL[1].FalloffStart" = 0.6015625
// "gL[1].Direction" = [0.97216796875, -0.220703125, -0.07861328125]
// "gL[1].FalloffEnd" = 10.28515625
// "gL[1].Position" = [-0.673828125, 3.1044921875, -3.8134765625]
// "gL[1].SpotPower" = 40.3125
// "gL[2].Strength" = [0.521484375, 0.830078125, 0.951171875]
// "gL[2].FalloffStart" = 2.9580078125
// "gL[2].Direction" = [0.643798828125, -0.302490234375, -0.702880859375]
// "gL[2].FalloffEnd" = 7.751953125
// "gL[2].Position" = [-1.4443359375, 1.2685546875, -2.1474609375]
// "gL[2].SpotPower" = 30.5
// "gL[3].Strength" = [0.90625, 0.8828125, 0.3642578125]
// "gL[3].FalloffStart" = 1.6455078125
// "gL[3].Direction" = [-0.053955078125, -0.787841796875, -0.613525390625]
// "gL[3].FalloffEnd" = 11.9052734375
// "gL[3].Position" = [-3.904296875, -2.8564453125, 1.2158203125]
// "gL[3].SpotPower" = 5.4375
// "gL[4].Strength" = [0.36328125, 0.814453125, 0.9208984375]
// "gL[4].FalloffStart" = 1.42578125
// "gL[4].Direction" = [-0.509521484375, -0.829345703125, 0.229248046875]
// "gL[4].FalloffEnd" = 9.021484375
// "gL[4].Position" = [-1.353515625, -1.220703125, -1.6611328125]
// "gL[4].SpotPower" = 37.1875
// "gL[5].Strength" = [0.5302734375, 0.28125, 0.884765625]
// "gL[5].FalloffStart" = 2.3876953125
// "gL[5].Direction" = [0.7255859375, -0.669921875, -0.15771484375]
// "gL[5].FalloffEnd" = 7.9423828125
// "gL[5].Position" = [0.490234375, 0.7265625, -2.67578125]
// "gL[5].SpotPower" = 24.375
// "gL[6].Strength" = [0.9541015625, 0.521484375, 0.45703125]
// "gL[6].FalloffStart" = 2.796875
// "gL[6].Direction" = [0.72998046875, -0.60546875, -0.31689453125]
// "gL[6].FalloffEnd" = 11.294921875
// "gL[6].Position" = [-3.212890625, -2.93359375, -1.8583984375]
// "gL[6].SpotPower" = 11.625
// "gL[7].Strength" = [0.40625, 0.75390625, 0.6689453125]
// "gL[7].FalloffStart" = 0.896484375
// "gL[7].Direction" = [-0.814208984375, -0.222900390625, 0.5361328125]
// "gL[7].FalloffEnd" = 7.296875
// "gL[7].Position" = [0.8974609375, 0.962890625, -2.099609375]
// "gL[7].SpotPower" = 8.625
// "gL[8].Strength" = [0.794921875, 0.5771484375, 0.4951171875]
// "gL[8].FalloffStart" = 1.6943359375
// "gL[8].Direction" = [0.544921875, -0.81884765625, -0.1796875]
// "gL[8].FalloffEnd" = 10.6455078125
// "gL[8].Position" = [-3.974609375, 3.0126953125, -3.74609375]
// "gL[8].SpotPower" = 47.1875
// "gL[9].Strength" = [0.99609375, 0.6455078125, 0.900390625]
// "gL[9].FalloffStart" = 2.1904296875
// "gL[9].Direction" = [0.59814453125, -0.772216796875, -0.2138671875]
// "gL[9].FalloffEnd" = 11.197265625
// "gL[9].Position" = [2.3564453125, -2.287109375, 2.5654296875]
// "gL[9].SpotPower" = 17.5625
// "gL[10].Strength" = [0.1083984375, 0.9404296875, 0.6240234375]
// "gL[10].FalloffStart" = 2.3544921875
// "gL[10].Direction" = [0.511474609375, -0.615478515625, 0.599853515625]
// "gL[10].FalloffEnd" = 7.1767578125
// "gL[10].Position" = [0.822265625, -2.1123046875, -3.134765625]
// "gL[10].SpotPower" = 16.375
// "gL[11].Strength" = [0.9189453125, 0.9462890625, 0.537109375]
// "gL[11].FalloffStart" = 2.041015625
// "gL[11].Direction" = [-0.780517578125, -0.513427734375, 0.356689453125]
// "gL[11].FalloffEnd" = 7.7099609375
// "gL[11].Position" = [2.1201171875, 2.5966796875, -0.3994140625]
// "gL[11].SpotPower" = 20.625
// "gL[12].Strength" = [0.2529296875, 0.3037109375, 0.8427734375]
// "gL[12].FalloffStart" = 1.150390625
// "gL[12].Direction" = [0.526611328125, -0.6640625, 0.53076171875]
// "gL[12].FalloffEnd" = 11.6669921875
// "gL[12].Position" = [2.4306640625, 2.1923828125, -0.603515625]
// "gL[12].SpotPower" = 40.3125
// "gL[13].Strength" = [0.9697265625, 0.7119140625, 0.1796875]
// "gL[13].FalloffStart" = 2.1572265625
// "gL[13].Direction" = [0.05078125, -0.913330078125, -0.40380859375]
// "gL[13].FalloffEnd" = 10.6748046875
// "gL[13].Position" = [1.328125, -0.716796875, 1.5703125]
// "gL[13].SpotPower" = 36.0625
// "gL[14].Strength" = [0.5029296875, 0.91015625, 0.5029296875]
// "gL[14].FalloffStart" = 0.97265625
// "gL[14].Direction" = [0.66650390625, -0.636962890625, 0.3876953125]
// "gL[14].FalloffEnd" = 10.8134765625
// "gL[14].Position" = [2.5322265625, -3.5224609375, -1.8837890625]
// "gL[14].SpotPower" = 37.0
// "gL[15].Strength" = [0.126953125, 0.77734375, 0.310546875]
// "gL[15].FalloffStart" = 2.9423828125
// "gL[15].Direction" = [-0.038330078125, -0.4130859375, -0.909912109375]
// "gL[15].FalloffEnd" = 6.7548828125
// "gL[15].Position" = [3.0185546875, -2.3388671875, -0.599609375]
// "gL[15].SpotPower" = 21.125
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
