// description = """
// ComputeLighting with 3 directional, 13 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "3", NUM_POINT_LIGHTS = "13", NUM_SPOT_LIGHTS = "0" }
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
// args = ["mat", "pos", "normal", "toEye", "gL[0]", "gL[1]", "gL[2]", "gL[3]", "gL[4]", "gL[5]", "gL[6]", "gL[7]", "gL[8]", "gL[9]", "gL[10]", "gL[11]", "gL[12]", "gL[13]", "gL[14]", "gL[15]"]
// kwargs = { num_dir = 3, num_point = 13, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.8798828125, 0.6806640625, 0.84375]
// "gL[0].FalloffStart" = 2.3046875
// "gL[0].Direction" = [-0.2021484375, -0.5390625, -0.817626953125]
// "gL[0].FalloffEnd" = 9.3056640625
// "gL[0].Position" = [1.2626953125, 1.92578125, -2.6884765625]
// "gL[0].SpotPower" = 14.8125
// "gL[1].Strength" = [0.55078125, 0.7705078125, 0.255859375]
// "gL[1].FalloffStart" = 1.9677734375
// "gL[1].Direction" = [-0.71533203125, -0.33154296875, -0.614990234375]
// "gL[1].FalloffEnd" = 9.6220703125
// "gL[1].Position" = [2.130859375, 0.7138671875, -0.3984375]
// "gL[1].SpotPower" = 26.0625
// "gL[2].Strength" = [0.35546875, 0.35546875, 0.6396484375]
// "gL[2].FalloffStart" = 1.0029296875
// "gL[2].Direction" = [-0.8740234375, -0.45556640625, -0.16943359375]
// "gL[2].FalloffEnd" = 9.40625
// "gL[2].Position" = [3.5244140625, -1.4052734375, 2.771484375]
// "gL[2].SpotPower" = 29.8125
// "gL[3].Strength" = [0.544921875, 0.3173828125, 0.2763671875]
// "gL[3].FalloffStart" = 2.134765625
// "gL[3].Direction" = [0.479248046875, -0.8759765625, -0.05419921875]
// "gL[3].FalloffEnd" = 11.8232421875
// "gL[3].Position" = [3.583984375, 1.076171875, -2.5068359375]
// "gL[3].SpotPower" = 9.5
// "gL[4].Strength" = [0.763671875, 0.90234375, 0.9423828125]
// "gL[4].FalloffStart" = 2.1201171875
// "gL[4].Direction" = [0.72216796875, -0.287109375, -0.62939453125]
// "gL[4].FalloffEnd" = 11.4091796875
// "gL[4].Position" = [-2.9189453125, -0.802734375, -3.82421875]
// "gL[4].SpotPower" = 20.5
// "gL[5].Strength" = [0.904296875, 0.8994140625, 0.1982421875]
// "gL[5].FalloffStart" = 1.0869140625
// "gL[5].Direction" = [-0.396240234375, -0.7333984375, 0.552490234375]
// "gL[5].FalloffEnd" = 8.5703125
// "gL[5].Position" = [2.7392578125, -0.875, 2.61328125]
// "gL[5].SpotPower" = 15.25
// "gL[6].Strength" = [0.5654296875, 0.9677734375, 0.1865234375]
// "gL[6].FalloffStart" = 2.8330078125
// "gL[6].Direction" = [-0.7763671875, -0.264892578125, -0.572021484375]
// "gL[6].FalloffEnd" = 8.802734375
// "gL[6].Position" = [1.5322265625, -1.7998046875, 1.607421875]
// "gL[6].SpotPower" = 11.8125
// "gL[7].Strength" = [0.8359375, 0.7041015625, 0.98828125]
// "gL[7].FalloffStart" = 0.8359375
// "gL[7].Direction" = [-0.482421875, -0.55517578125, 0.677490234375]
// "gL[7].FalloffEnd" = 6.462890625
// "gL[7].Position" = [3.4013671875, 1.873046875, -1.08203125]
// "gL[7].SpotPower" = 3.3125
// "gL[8].Strength" = [0.98828125, 0.814453125, 0.52734375]
// "gL[8].FalloffStart" = 2.72265625
// "gL[8].Direction" = [0.154541015625, -0.68603515625, 0.7109375]
// "gL[8].FalloffEnd" = 10.181640625
// "gL[8].Position" = [-1.1123046875, 1.537109375, 1.04296875]
// "gL[8].SpotPower" = 36.0
// "gL[9].Strength" = [0.6171875, 0.4892578125, 0.93359375]
// "gL[9].FalloffStart" = 2.6240234375
// "gL[9].Direction" = [-0.00341796875, -0.94677734375, 0.321533203125]
// "gL[9].FalloffEnd" = 9.9140625
// "gL[9].Position" = [2.9931640625, -2.8232421875, -3.2421875]
// "gL[9].SpotPower" = 29.25
// "gL[10].Strength" = [0.5, 0.5341796875, 0.8701171875]
// "gL[10].FalloffStart" = 1.669921875
// "gL[10].Direction" = [0.107421875, -0.751708984375, 0.650634765625]
// "gL[10].FalloffEnd" = 9.9169921875
// "gL[10].Position" = [0.478515625, -3.6943359375, 1.8486328125]
// "gL[10].SpotPower" = 46.3125
// "gL[11].Strength" = [0.65625, 0.845703125, 0.2099609375]
// "gL[11].FalloffStart" = 1.1982421875
// "gL[11].Direction" = [-0.82373046875, -0.532470703125, -0.1953125]
// "gL[11].FalloffEnd" = 8.283203125
// "gL[11].Position" = [0.4775390625, -2.8896484375, 1.5029296875]
// "gL[11].SpotPower" = 42.5625
// "gL[12].Strength" = [0.8271484375, 0.1044921875, 0.521484375]
// "gL[12].FalloffStart" = 1.365234375
// "gL[12].Direction" = [0.58154296875, -0.6748046875, -0.45458984375]
// "gL[12].FalloffEnd" = 11.703125
// "gL[12].Position" = [3.4306640625, -3.6220703125, 1.109375]
// "gL[12].SpotPower" = 22.625
// "gL[13].Strength" = [0.935546875, 0.236328125, 0.3056640625]
// "gL[13].FalloffStart" = 2.0146484375
// "gL[13].Direction" = [-0.55517578125, -0.476318359375, 0.681884765625]
// "gL[13].FalloffEnd" = 6.2998046875
// "gL[13].Position" = [-1.05859375, 1.98046875, 2.2255859375]
// "gL[13].SpotPower" = 38.75
// "gL[14].Strength" = [0.330078125, 0.5322265625, 0.814453125]
// "gL[14].FalloffStart" = 2.869140625
// "gL[14].Direction" = [0.18798828125, -0.5419921875, -0.819091796875]
// "gL[14].FalloffEnd" = 9.697265625
// "gL[14].Position" = [-2.3671875, -1.2734375, 1.7470703125]
// "gL[14].SpotPower" = 38.9375
// "gL[15].Strength" = [0.876953125, 0.9560546875, 0.619140625]
// "gL[15].FalloffStart" = 2.4619140625
// "gL[15].Direction" = [0.0361328125, -0.98046875, -0.193359375]
// "gL[15].FalloffEnd" = 7.8759765625
// "gL[15].Position" = [-3.9677734375, -0.166015625, 0.97265625]
// "gL[15].SpotPower" = 42.1875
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
