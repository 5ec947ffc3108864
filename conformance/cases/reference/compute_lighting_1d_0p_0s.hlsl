// description = """
// ComputeLighting with 1 directional, 0 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "1", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "0" }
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
// args = ["mat", "pos", "normal", "toEye", "gL[0]"]
// kwargs = { num_dir = 1, num_point = 0, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.98046875, 0.7373046875, 0.2998046875]
// "gL[0].FalloffStart" = 1.7890625
// "gL[0].Direction" = [-0.744140625, -0.62939453125, 0.22412109375]
// "gL[0].FalloffEnd" = 9.3681640625
// "gL[0].Position" = [2.30859375, 1.5791015625, -0.767578125]
// "gL[0].SpotPower" = 24.4375
// "gL[1].Strength" = [0.3115234375, 0.1328125, 0.955078125]
// "gL[1].FalloffStart" = 1.236328125
// "gL[1].Direction" = [-0.046142578125, -0.856689453125, -0.513671875]
// "gL[1].FalloffEnd" = 6.759765625
// "gL[1].Position" = [-0.20703125, 3.083984375, 3.248046875]
// "gL[1].SpotPower" = 15.625
// "gL[2].Strength" = [0.923828125, 0.6357421875, 0.845703125]
// "gL[2].FalloffStart" = 1.0048828125
// "gL[2].Direction" = [0.0810546875, -0.562255859375, 0.822998046875]
// "gL[2].FalloffEnd" = 8.5634765625
// "gL[2].Position" = [-1.1962890625, 1.00390625, -3.236328125]
// "gL[2].SpotPower" = 6.875
// "gL[3].Strength" = [0.470703125, 0.6123046875, 0.310546875]
// "gL[3].FalloffStart" = 1.802734375
// "gL[3].Direction" = [-0.375244140625, -0.88818359375, 0.26513671875]
// "gL[3].FalloffEnd" = 6.3115234375
// "gL[3].Position" = [0.4541015625, -0.0537109375, -3.5087890625]
// "gL[3].SpotPower" = 36.75
// "gL[4].Strength" = [0.146484375, 0.869140625, 0.6181640625]
// "gL[4].FalloffStart" = 2.9697265625
// "gL[4].Direction" = [0.473876953125, -0.87109375, -0.128173828125]
// "gL[4].FalloffEnd" = 9.244140625
// "gL[4].Position" = [-0.0185546875, -3.8203125, -3.8681640625]
// "gL[4].SpotPower" = 20.125
// "gL[5].Strength" = [0.22265625, 0.890625, 0.4921875]
// "gL[5].FalloffStart" = 2.8095703125
// "gL[5].Direction" = [-0.7236328125, -0.274658203125, 0.633056640625]
// "gL[5].FalloffEnd" = 10.1923828125
// "gL[5].Position" = [-1.287109375, -1.380859375, 2.5166015625]
// "gL[5].SpotPower" = 16.1875
// "gL[6].Strength" = [0.7333984375, 0.6435546875, 0.16015625]
// "gL[6].FalloffStart" = 2.5068359375
// "gL[6].Direction" = [-0.6337890625, -0.336669921875, 0.6962890625]
// "gL[6].FalloffEnd" = 10.4091796875
// "gL[6].Position" = [-2.74609375, 3.939453125, 1.4755859375]
// "gL[6].SpotPower" = 8.875
// "gL[7].Strength" = [0.794921875, 0.646484375, 0.958984375]
// "gL[7].FalloffStart" = 1.0703125
// "gL[7].Direction" = [-0.45556640625, -0.44189453125, 0.772705078125]
// "gL[7].FalloffEnd" = 6.3740234375
// "gL[7].Position" = [-1.322265625, -1.9814453125, 3.255859375]
// "gL[7].SpotPower" = 47.0625
// "gL[8].Strength" = [0.5908203125, 0.8955078125, 0.705078125]
// "gL[8].FalloffStart" = 1.7568359375
// "gL[8].Direction" = [0.338623046875, -0.4892578125, 0.8037109375]
// "gL[8].FalloffEnd" = 11.8583984375
// "gL[8].Position" = [-0.07421875, -0.486328125, 1.888671875]
// "gL[8].SpotPower" = 12.0
// "gL[9].Strength" = [0.1259765625, 0.47265625, 0.1796875]
// "gL[9].FalloffStart" = 2.7607421875
// "gL[9].Direction" = [0.76171875, -0.645263671875, 0.0576171875]
// "gL[9].FalloffEnd" = 6.619140625
// "gL[9].Position" = [-1.7216796875, 0.3359375, -1.1689453125]
// "gL[9].SpotPower" = 6.125
// "gL[10].Strength" = [0.76171875, 0.8056640625, 0.8115234375]
// "gL[10].FalloffStart" = 2.8017578125
// "gL[10].Direction" = [-0.44384765625, -0.23681640625, -0.8642578125]
// "gL[10].FalloffEnd" = 11.3623046875
// "gL[10].Position" = [-3.4423828125, -0.3134765625, -0.806640625]
// "gL[10].SpotPower" = 8.6875
// "gL[11].Strength" = [0.677734375, 0.7431640625, 0.1904296875]
// "gL[11].FalloffStart" = 1.28125
// "gL[11].Direction" = [0.3623046875, -0.930908203125, -0.044921875]
// "gL[11].FalloffEnd" = 6.5478515625
// "gL[11].Position" = [3.3515625, -0.96484375, 0.220703125]
// "gL[11].SpotPower" = 47.875
// "gL[12].Strength" = [0.443359375, 0.4013671875, 0.736328125]
// "gL[12].FalloffStart" = 2.2275390625
// "gL[12].Direction" = [0.197265625, -0.975830078125, 0.093505859375]
// "gL[12].FalloffEnd" = 7.3076171875
// "gL[12].Position" = [1.08203125, 1.03125, -2.3759765625]
// "gL[12].SpotPower" = 30.0625
// "gL[13].Strength" = [0.3984375, 0.4072265625, 0.98828125]
// "gL[13].FalloffStart" = 1.94140625
// "gL[13].Direction" = [0.427490234375, -0.40283203125, 0.809326171875]
// "gL[13].FalloffEnd" = 10.068359375
// "gL[13].Position" = [-0.6396484375, -2.4443359375, 2.435546875]
// "gL[13].SpotPower" = 45.3125
// "gL[14].Strength" = [0.9501953125, 0.5751953125, 0.9716796875]
// "gL[14].FalloffStart" = 0.5634765625
// "gL[14].Direction" = [0.477294921875, -0.572998046875, 0.666015625]
// "gL[14].FalloffEnd" = 8.166015625
// "gL[14].Position" = [-1.9521484375, -1.08984375, -0.1591796875]
// "gL[14].SpotPower" = 19.75
// "gL[15].Strength" = [0.3955078125, 0.603515625, 0.9775390625]
// "gL[15].FalloffStart" = 0.712890625
// "gL[15].Direction" = [-0.645263671875, -0.44091796875, 0.623779296875]
// "gL[15].FalloffEnd" = 6.3369140625
// "gL[15].Position" = [-1.591796875, -1.2548828125, -0.1484375]
// "gL[15].SpotPower" = 3.4375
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
