// description = """
// ComputeLighting with 3 directional, 0 point and 13 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "3", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "13" }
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
// kwargs = { num_dir = 3, num_point = 0, num_spot = 13 }
// [uniforms]
// "gL[0].Strength" = [0.8896484375, 0.8935546875, 0.48046875]
// "gL[0].FalloffStart" = 2.1689453125
// "gL[0].Direction" = [-0.556884765625, -0.326904296875, -0.763427734375]
// "gL[0].FalloffEnd" = 6.93359375
// "gL[0].Position" = [3.1611328125, 0.0771484375, 0.037109375]
// "gL[0].SpotPower" = 10.875
// "gL[1].Strength" = [0.3720703125, 0.328125, 0.943359375]
// "gL[1].FalloffStart" = 2.76171875
// "gL[1].Direction" = [0.89599609375, -0.439208984375, -0.06689453125]
// "gL[1].FalloffEnd" = 10.8134765625
// "gL[1].Position" = [-0.2958984375, 0.9794921875, 1.3759765625]
// "gL[1].SpotPower" = 12.6875
// "gL[2].Strength" = [0.892578125, 0.599609375, 0.8486328125]
// "gL[2].FalloffStart" = 1.5751953125
// "gL[2].Direction" = [-0.21435546875, -0.961669921875, -0.17138671875]
// "gL[2].FalloffEnd" = 7.48828125
// "gL[2].Position" = [0.482421875, 0.2275390625, -3.865234375]
// "gL[2].SpotPower" = 19.5625
// "gL[3].Strength" = [0.591796875, 0.509765625, 0.3076171875]
// "gL[3].FalloffStart" = 2.875
// "gL[3].Direction" = [0.224853515625, -0.970947265625, -0.0810546875]
// "gL[3].FalloffEnd" = 8.6650390625
// "gL[3].Position" = [-2.0859375, -2.8720703125, 2.9072265625]
// "gL[3].SpotPower" = 3.5
// "gL[4].Strength" = [0.875, 0.41796875, 0.673828125]
// "gL[4].FalloffStart" = 1.4599609375
// "gL[4].Direction" = [-0.32568359375, -0.446044921875, -0.833740234375]
// "gL[4].FalloffEnd" = 9.556640625
// "gL[4].Position" = [3.6728515625, -2.8134765625, 3.6552734375]
// "gL[4].SpotPower" = 8.375
// "gL[5].Strength" = [0.4013671875, 0.3779296875, 0.484375]
// "gL[5].FalloffStart" = 1.484375
// "gL[5].Direction" = [0.24951171875, -0.8046875, 0.538818359375]
// "gL[5].FalloffEnd" = 6.9306640625
// "gL[5].Position" = [-3.8564453125, 0.3896484375, 1.0693359375]
// "gL[5].SpotPower" = 30.375
// "gL[6].Strength" = [0.919921875, 0.5703125, 0.9912109375]
// "gL[6].FalloffStart" = 2.6103515625
// "gL[6].Direction" = [0.12255859375, -0.896240234375, -0.42626953125]
// "gL[6].FalloffEnd" = 9.8837890625
// "gL[6].Position" = [-1.2958984375, -0.7197265625, 1.1904296875]
// "gL[6].SpotPower" = 14.9375
// "gL[7].Strength" = [0.59765625, 0.2255859375, 0.2138671875]
// "gL[7].FalloffStart" = 2.513671875
// "gL[7].Direction" = [0.537353515625, -0.26611328125, -0.800048828125]
// "gL[7].FalloffEnd" = 11.1474609375
// "gL[7].Position" = [3.505859375, 2.4736328125, -3.3310546875]
// "gL[7].SpotPower" = 20.625
// "gL[8].Strength" = [0.478515625, 0.9462890625, 0.453125]
// "gL[8].FalloffStart" = 2.697265625
// "gL[8].Direction" = [-0.677734375, -0.351318359375, 0.64599609375]
// "gL[8].FalloffEnd" = 7.5439453125
// "gL[8].Position" = [-0.7783203125, -2.068359375, -1.3798828125]
// "gL[8].SpotPower" = 43.375
// "gL[9].Strength" = [0.3544921875, 0.361328125, 0.8291015625]
// "gL[9].FalloffStart" = 2.150390625
// "gL[9].Direction" = [-0.271240234375, -0.52685546875, 0.805419921875]
// "gL[9].FalloffEnd" = 7.490234375
// "gL[9].Position" = [0.6318359375, -0.740234375, 3.0478515625]
// "gL[9].SpotPower" = 47.4375
// "gL[10].Strength" = [0.6318359375, 0.3173828125, 0.4326171875]
// "gL[10].FalloffStart" = 2.349609375
// "gL[10].Direction" = [0.39892578125, -0.45556640625, 0.7958984375]
// "gL[10].FalloffEnd" = 11.8642578125
// "gL[10].Position" = [-3.845703125, 3.080078125, 1.83984375]
// "gL[10].SpotPower" = 36.0625
// "gL[11].Strength" = [0.443359375, 0.7509765625, 0.5322265625]
// "gL[11].FalloffStart" = 1.701171875
// "gL[11].Direction" = [0.424560546875, -0.895751953125, -0.1318359375]
// "gL[11].FalloffEnd" = 7.513671875
// "gL[11].Position" = [2.5166015625, 0.8779296875, 0.224609375]
// "gL[11].SpotPower" = 36.0
// "gL[12].Strength" = [0.6376953125, 0.625, 0.1279296875]
// "gL[12].FalloffStart" = 0.802734375
// "gL[12].Direction" = [-0.961669921875, -0.265625, -0.067138671875]
// "gL[12].FalloffEnd" = 10.1943359375
// "gL[12].Position" = [-1.3056640625, 0.16796875, 3.458984375]
// "gL[12].SpotPower" = 4.5625
// "gL[13].Strength" = [0.6171875, 0.28515625, 0.9208984375]
// "gL[13].FalloffStart" = 0.8486328125
// "gL[13].Direction" = [-0.3759765625, -0.654052734375, -0.656494140625]
// "gL[13].FalloffEnd" = 8.34765625
// "gL[13].Position" = [-1.419921875, -2.921875, 2.13671875]
// "gL[13].SpotPower" = 6.0625
// "gL[14].Strength" = [0.75390625, 0.7509765625, 0.6044921875]
// "gL[14].FalloffStart" = 2.5166015625
// "gL[14].Direction" = [-0.890625, -0.245849609375, -0.382568359375]
// "gL[14].FalloffEnd" = 8.10546875
// "gL[14].Position" = [-1.3720703125, -0.7607421875, 2.482421875]
// "gL[14].SpotPower" = 33.0
// "gL[15].Strength" = [0.318359375, 0.5732421875, 0.7265625]
// "gL[15].FalloffStart" = 0.5966796875
// "gL[15].Direction" = [-0.80859375, -0.50439453125, -0.302978515625]
// "gL[15].FalloffEnd" = 7.8857421875
// "gL[15].Position" = [-0.3642578125, -1.8876953125, 3.01171875]
// "gL[15].SpotPower" = 3.0625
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
