// description = """
// ComputeLighting with 0 directional, 16 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "16", NUM_SPOT_LIGHTS = "0" }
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
// kwargs = { num_dir = 0, num_point = 16, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.5, 0.3017578125, 0.4541015625]
// "gL[0].FalloffStart" = 2.7802734375
// "gL[0].Direction" = [0.1591796875, -0.7685546875, 0.61962890625]
// "gL[0].FalloffEnd" = 11.6533203125
// "gL[0].Position" = [-3.8994140625, -2.3056640625, 1.5634765625]
// "gL[0].SpotPower" = 11.125
// "gL[1].Strength" = [0.9736328125, 0.9326171875, 0.5400390625]
// "gL[1].FalloffStart" = 2.900390625
// "gL[1].Direction" = [0.034423828125, -0.34912109375, -0.9365234375]
// "gL[1].FalloffEnd" = 10.1708984375
// "gL[1].Position" = [-0.291015625, -3.5166015625, 2.669921875]
// "gL[1].SpotPower" = 21.9375
// "gL[2].Strength" = [0.3759765625, 0.298828125, 0.3203125]
// "gL[2].FalloffStart" = 0.771484375
// "gL[2].Direction" = [0.111083984375, -0.344482421875, 0.93212890625]
// "gL[2].FalloffEnd" = 6.6552734375
// "gL[2].Position" = [-3.8798828125, -3.8662109375, 0.8525390625]
// "gL[2].SpotPower" = 31.0
// "gL[3].Strength" = [0.880859375, 0.7861328125, 0.390625]
// "gL[3].FalloffStart" = 0.7578125
// "gL[3].Direction" = [0.1943359375, -0.927490234375, -0.319091796875]
// "gL[3].FalloffEnd" = 9.869140625
// "gL[3].Position" = [-2.546875, 2.6494140625, 2.875]
// "gL[3].SpotPower" = 3.4375
// "gL[4].Strength" = [0.3681640625, 0.8828125, 0.359375]
// "gL[4].FalloffStart" = 2.873046875
// "gL[4].Direction" = [0.156494140625, -0.3134765625, -0.9365234375]
// "gL[4].FalloffEnd" = 6.083984375
// "gL[4].Position" = [3.1171875, 3.92578125, 2.912109375]
// "gL[4].SpotPower" = 2.3125
// "gL[5].Strength" = [0.515625, 0.4130859375, 0.822265625]
// "gL[5].FalloffStart" = 1.5166015625
// "gL[5].Direction" = [-0.10009765625, -0.21337890625, -0.971923828125]
// "gL[5].FalloffEnd" = 9.1416015625
// "gL[5].Position" = [-0.173828125, -3.5771484375, 2.9150390625]
// "gL[5].SpotPower" = 25.6875
// "gL[6].Strength" = [0.1630859375, 0.3505859375, 0.4462890625]
// "gL[6].FalloffStart" = 2.2978515625
// "gL[6].Direction" = [-0.775390625, -0.486328125, 0.40283203125]
// "gL[6].FalloffEnd" = 9.4208984375
// "gL[6].Position" = [1.2900390625, 3.28515625, -3.9873046875]
// "gL[6].SpotPower" = 25.4375
// "gL[7].Strength" = [0.3330078125, 0.427734375, 0.1982421875]
// "gL[7].FalloffStart" = 1.314453125
// "gL[7].Direction" = [-0.727783203125, -0.379150390625, 0.571533203125]
// "gL[7].FalloffEnd" = 7.8251953125
// "gL[7].Position" = [-2.341796875, -2.3310546875, -0.1884765625]
// "gL[7].SpotPower" = 11.125
// "gL[8].Strength" = [0.541015625, 0.943359375, 0.2177734375]
// "gL[8].FalloffStart" = 1.884765625
// "gL[8].Direction" = [-0.5810546875, -0.763671875, -0.28125]
// "gL[8].FalloffEnd" = 8.42578125
// "gL[8].Position" = [-2.021484375, -1.8896484375, 0.35546875]
// "gL[8].SpotPower" = 23.3125
// "gL[9].Strength" = [0.669921875, 0.6552734375, 0.8603515625]
// "gL[9].FalloffStart" = 1.2958984375
// "gL[9].Direction" = [0.61572265625, -0.26318359375, 0.74267578125]
// "gL[9].FalloffEnd" = 9.33984375
// "gL[9].Position" = [3.9208984375, 1.310546875, -2.775390625]
// "gL[9].SpotPower" = 26.1875
// "gL[10].Strength" = [0.8974609375, 0.955078125, 0.12890625]
// "gL[10].FalloffStart" = 2.5244140625
// "gL[10].Direction" = [0.083251953125, -0.983154296875, -0.1630859375]
// "gL[10].FalloffEnd" = 10.6748046875
// "gL[10].Position" = [1.0517578125, 2.8994140625, 0.4267578125]
// "gL[10].SpotPower" = 23.9375
// "gL[11].Strength" = [0.4892578125, 0.56640625, 0.642578125]
// "gL[11].FalloffStart" = 1.279296875
// "gL[11].Direction" = [-0.270263671875, -0.749755859375, -0.60400390625]
// "gL[11].FalloffEnd" = 6.177734375
// "gL[11].Position" = [0.8779296875, -2.3515625, 2.236328125]
// "gL[11].SpotPower" = 28.125
// "gL[12].Strength" = [0.1220703125, 0.4541015625, 0.79296875]
// "gL[12].FalloffStart" = 1.748046875
// "gL[12].Direction" = [-0.0341796875, -0.9873046875, 0.15576171875]
// "gL[12].FalloffEnd" = 8.3701171875
// "gL[12].Position" = [3.21484375, 3.015625, 2.33203125]
// "gL[12].SpotPower" = 10.875
// "gL[13].Strength" = [0.412109375, 0.2421875, 0.123046875]
// "gL[13].FalloffStart" = 2.9619140625
// "gL[13].Direction" = [0.46142578125, -0.45751953125, 0.76025390625]
// "gL[13].FalloffEnd" = 7.0751953125
// "gL[13].Position" = [-2.37109375, 2.2099609375, -2.6904296875]
// "gL[13].SpotPower" = 20.6875
// "gL[14].Strength" = [0.4736328125, 0.23828125, 0.3544921875]
// "gL[14].FalloffStart" = 1.2216796875
// "gL[14].Direction" = [-0.11962890625, -0.670654296875, -0.732177734375]
// "gL[14].FalloffEnd" = 10.5869140625
// "gL[14].Position" = [2.3935546875, -3.9599609375, 3.3984375]
// "gL[14].SpotPower" = 45.375
// "gL[15].Strength" = [0.50390625, 0.2314453125, 0.3876953125]
// "gL[15].FalloffStart" = 1.4921875
// "gL[15].Direction" = [-0.51611328125, -0.815185546875, 0.262451171875]
// "gL[15].FalloffEnd" = 9.9453125
// "gL[15].Position" = [-1.9140625, -1.3984375, -0.072265625]
// "gL[15].SpotPower" = 5.8125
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
