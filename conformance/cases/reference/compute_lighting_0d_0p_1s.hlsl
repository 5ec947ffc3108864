// description = """
// ComputeLighting with 0 directional, 0 point and 1 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "1" }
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
// kwargs = { num_dir = 0, num_point = 0, num_spot = 1 }
// [uniforms]
// "gL[0].Strength" = [0.8173828125, 0.15234375, 0.7841796875]
// "gL[0].FalloffStart" = 2.6572265625
// "gL[0].Direction" = [-0.431884765625, -0.5810546875, 0.689697265625]
// "gL[0].FalloffEnd" = 8.4052734375
// "gL[0].Position" = [0.5771484375, 0.8623046875, -3.59375]
// "gL[0].SpotPower" = 35.875
// "gL[1].Strength" = [0.7373046875, 0.9296875, 0.7431640625]
// "gL[1].FalloffStart" = 2.1396484375
// "gL[1].Direction" = [0.6044921875, -0.796630859375, 0.005126953125]
// "gL[1].FalloffEnd" = 11.3701171875
// "gL[1].Position" = [3.4111328125, -3.84765625, 3.021484375]
// "gL[1].SpotPower" = 31.25
// "gL[2].Strength" = [0.4658203125, 0.216796875, 0.8759765625]
// "gL[2].FalloffStart" = 1.134765625
// "gL[2].Direction" = [0.2119140625, -0.96875, 0.12890625]
// "gL[2].FalloffEnd" = 8.3525390625
// "gL[2].Position" = [-1.546875, -2.6708984375, -3.7158203125]
// "gL[2].SpotPower" = 42.1875
// "gL[3].Strength" = [0.6474609375, 0.10546875, 0.62109375]
// "gL[3].FalloffStart" = 2.416015625
// "gL[3].Direction" = [0.037841796875, -0.28173828125, -0.958740234375]
// "gL[3].FalloffEnd" = 10.0234375
// "gL[3].Position" = [2.732421875, -3.560546875, -2.97265625]
// "gL[3].SpotPower" = 7.5625
// "gL[4].Strength" = [0.52734375, 0.685546875, 0.337890625]
// "gL[4].FalloffStart" = 2.5712890625
// "gL[4].Direction" = [-0.783935546875, -0.609619140625, 0.11669921875]
// "gL[4].FalloffEnd" = 11.373046875
// "gL[4].Position" = [-3.1376953125, 0.8876953125, 0.228515625]
// "gL[4].SpotPower" = 23.875
// "gL[5].Strength" = [0.806640625, 0.3271484375, 0.9111328125]
// "gL[5].FalloffStart" = 1.3251953125
// "gL[5].Direction" = [-0.9130859375, -0.215576171875, 0.345947265625]
// "gL[5].FalloffEnd" = 10.2373046875
// "gL[5].Position" = [2.5341796875, 3.26953125, -2.990234375]
// "gL[5].SpotPower" = 10.4375
// "gL[6].Strength" = [0.7919921875, 0.8056640625, 0.328125]
// "gL[6].FalloffStart" = 2.70703125
// "gL[6].Direction" = [0.850341796875, -0.1982421875, 0.4873046875]
// "gL[6].FalloffEnd" = 10.7841796875
// "gL[6].Position" = [-3.4921875, -2.0732421875, 1.7392578125]
// "gL[6].SpotPower" = 31.8125
// "gL[7].Strength" = [0.4990234375, 0.2265625, 0.15625]
// "gL[7].FalloffStart" = 1.2001953125
// "gL[7].Direction" = [0.6328125, -0.281494140625, 0.721435546875]
// "gL[7].FalloffEnd" = 11.5576171875
// "gL[7].Position" = [-0.1279296875, -1.9443359375, 3.1455078125]
// "gL[7].SpotPower" = 46.375
// "gL[8].Strength" = [0.51953125, 0.916015625, 0.4931640625]
// "gL[8].FalloffStart" = 0.8134765625
// "gL[8].Direction" = [0.04443359375, -0.9375, 0.344970703125]
// "gL[8].FalloffEnd" = 7.279296875
// "gL[8].Position" = [-3.220703125, 3.6923828125, 1.1591796875]
// "gL[8].SpotPower" = 29.625
// "gL[9].Strength" = [0.7490234375, 0.9052734375, 0.794921875]
// "gL[9].FalloffStart" = 1.7060546875
// "gL[9].Direction" = [-0.6943359375, -0.71435546875, 0.08837890625]
// "gL[9].FalloffEnd" = 7.677734375
// "gL[9].Position" = [3.205078125, -0.8779296875, 2.7607421875]
// "gL[9].SpotPower" = 2.125
// "gL[10].Strength" = [0.20703125, 0.8818359375, 0.58984375]
// "gL[10].FalloffStart" = 1.2578125
// "gL[10].Direction" = [0.58251953125, -0.733642578125, 0.35009765625]
// "gL[10].FalloffEnd" = 11.330078125
// "gL[10].Position" = [0.03515625, 1.685546875, -0.42578125]
// "gL[10].SpotPower" = 20.375
// "gL[11].Strength" = [0.634765625, 0.296875, 0.5771484375]
// "gL[11].FalloffStart" = 2.7265625
// "gL[11].Direction" = [0.50634765625, -0.314453125, -0.802978515625]
// "gL[11].FalloffEnd" = 6.2880859375
// "gL[11].Position" = [-0.634765625, -2.375, -0.619140625]
// "gL[11].SpotPower" = 11.4375
// "gL[12].Strength" = [0.7724609375, 0.2080078125, 0.6953125]
// "gL[12].FalloffStart" = 1.5107421875
// "gL[12].Direction" = [-0.05810546875, -0.419677734375, -0.90576171875]
// "gL[12].FalloffEnd" = 6.626953125
// "gL[12].Position" = [-3.591796875, 1.7763671875, -1.22265625]
// "gL[12].SpotPower" = 43.0625
// "gL[13].Strength" = [0.65625, 0.162109375, 0.9921875]
// "gL[13].FalloffStart" = 1.982421875
// "gL[13].Direction" = [-0.365478515625, -0.408935546875, 0.836181640625]
// "gL[13].FalloffEnd" = 10.0498046875
// "gL[13].Position" = [0.2431640625, -1.666015625, 0.509765625]
// "gL[13].SpotPower" = 20.5625
// "gL[14].Strength" = [0.337890625, 0.28125, 0.126953125]
// "gL[14].FalloffStart" = 1.6845703125
// "gL[14].Direction" = [0.581787109375, -0.706787109375, -0.402587890625]
// "gL[14].FalloffEnd" = 10.6376953125
// "gL[14].Position" = [0.7568359375, -0.0546875, -3.83984375]
// "gL[14].SpotPower" = 5.5
// "gL[15].Strength" = [0.685546875, 0.16796875, 0.8974609375]
// "gL[15].FalloffStart" = 0.712890625
// "gL[15].Direction" = [0.86376953125, -0.395263671875, 0.312255859375]
// "gL[15].FalloffEnd" = 9.521484375
// "gL[15].Position" = [-3.8056640625, 0.9638671875, -1.4423828125]
// "gL[15].SpotPower" = 41.125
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
