// description = """
// ComputeLighting with 0 directional, 1 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "1", NUM_SPOT_LIGHTS = "0" }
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
// kwargs = { num_dir = 0, num_point = 1, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.7041015625, 0.87109375, 0.322265625]
// "gL[0].FalloffStart" = 0.7080078125
// "gL[0].Direction" = [-0.18896484375, -0.965087890625, -0.181884765625]
// "gL[0].FalloffEnd" = 10.373046875
// "gL[0].Position" = [-2.365234375, 2.671875, 0.0791015625]
// "gL[0].SpotPower" = 25.25
// "gL[1].Strength" = [0.9970703125, 0.6181640625, 0.2314453125]
// "gL[1].FalloffStart" = 1.6943359375
// "gL[1].Direction" = [0.1162109375, -0.40771484375, -0.90576171875]
// "gL[1].FalloffEnd" = 10.2421875
// "gL[1].Position" = [-2.8134765625, 0.04296875, 3.27734375]
// "gL[1].SpotPower" = 47.9375
// "gL[2].Strength" = [0.80859375, 0.9990234375, 0.7607421875]
// "gL[2].FalloffStart" = 0.9765625
// "gL[2].Direction" = [0.26953125, -0.851806640625, 0.44921875]
// "gL[2].FalloffEnd" = 6.31640625
// "gL[2].Position" = [2.9521484375, -2.1728515625, -3.49609375]
// "gL[2].SpotPower" = 33.3125
// "gL[3].Strength" = [0.6123046875, 0.314453125, 0.576171875]
// "gL[3].FalloffStart" = 1.009765625
// "gL[3].Direction" = [-0.718994140625, -0.46533203125, 0.516357421875]
// "gL[3].FalloffEnd" = 11.103515625
// "gL[3].Position" = [2.9794921875, -3.7998046875, -3.6298828125]
// "gL[3].SpotPower" = 30.625
// "gL[4].Strength" = [0.2021484375, 0.8798828125, 0.978515625]
// "gL[4].FalloffStart" = 2.578125
// "gL[4].Direction" = [-0.03369140625, -0.324951171875, 0.945068359375]
// "gL[4].FalloffEnd" = 6.2158203125
// "gL[4].Position" = [1.8349609375, -3.142578125, -4.0]
// "gL[4].SpotPower" = 33.0
// "gL[5].Strength" = [0.1787109375, 0.9638671875, 0.587890625]
// "gL[5].FalloffStart" = 2.0908203125
// "gL[5].Direction" = [-0.633544921875, -0.701904296875, 0.32568359375]
// "gL[5].FalloffEnd" = 10.7568359375
// "gL[5].Position" = [3.48828125, -1.4580078125, 0.3212890625]
// "gL[5].SpotPower" = 14.25
// "gL[6].Strength" = [0.54296875, 0.1123046875, 0.5009765625]
// "gL[6].FalloffStart" = 2.0751953125
// "gL[6].Direction" = [0.33935546875, -0.364990234375, -0.866943359375]
// "gL[6].FalloffEnd" = 7.4345703125
// "gL[6].Position" = [-0.171875, 3.1982421875, -2.9169921875]
// "gL[6].SpotPower" = 29.4375
// "gL[7].Strength" = [0.3212890625, 0.8359375, 0.30078125]
// "gL[7].FalloffStart" = 2.8779296875
// "gL[7].Direction" = [-0.698486328125, -0.714111328125, 0.046142578125]
// "gL[7].FalloffEnd" = 8.501953125
// "gL[7].Position" = [3.1416015625, 0.6787109375, 0.453125]
// "gL[7].SpotPower" = 31.5
// "gL[8].Strength" = [0.443359375, 0.220703125, 0.900390625]
// "gL[8].FalloffStart" = 2.318359375
// "gL[8].Direction" = [-0.212890625, -0.580078125, -0.786376953125]
// "gL[8].FalloffEnd" = 9.2734375
// "gL[8].Position" = [2.6142578125, -3.1708984375, -3.6416015625]
// "gL[8].SpotPower" = 43.0
// "gL[9].Strength" = [0.8125, 0.4404296875, 0.177734375]
// "gL[9].FalloffStart" = 1.6533203125
// "gL[9].Direction" = [-0.2041015625, -0.878173828125, -0.4326171875]
// "gL[9].FalloffEnd" = 9.072265625
// "gL[9].Position" = [-1.7041015625, 3.2373046875, -0.79296875]
// "gL[9].SpotPower" = 33.4375
// "gL[10].Strength" = [0.2578125, 0.5654296875, 0.33984375]
// "gL[10].FalloffStart" = 0.7109375
// "gL[10].Direction" = [-0.927490234375, -0.3212890625, 0.19140625]
// "gL[10].FalloffEnd" = 8.9853515625
// "gL[10].Position" = [-0.603515625, 1.47265625, 0.8349609375]
// "gL[10].SpotPower" = 9.375
// "gL[11].Strength" = [0.8857421875, 0.1669921875, 0.771484375]
// "gL[11].FalloffStart" = 1.8310546875
// "gL[11].Direction" = [0.896728515625, -0.20703125, -0.391357421875]
// "gL[11].FalloffEnd" = 7.2197265625
// "gL[11].Position" = [2.201171875, 0.3720703125, -2.0244140625]
// "gL[11].SpotPower" = 47.75
// "gL[12].Strength" = [0.375, 0.6513671875, 0.37109375]
// "gL[12].FalloffStart" = 2.18359375
// "gL[12].Direction" = [0.822509765625, -0.2392578125, -0.515869140625]
// "gL[12].FalloffEnd" = 9.158203125
// "gL[12].Position" = [1.21484375, -3.3544921875, -2.9052734375]
// "gL[12].SpotPower" = 12.0
// "gL[13].Strength" = [0.3388671875, 0.341796875, 0.2373046875]
// "gL[13].FalloffStart" = 2.8271484375
// "gL[13].Direction" = [0.169677734375, -0.846923828125, -0.50390625]
// "gL[13].FalloffEnd" = 7.146484375
// "gL[13].Position" = [-1.974609375, 1.158203125, 3.6611328125]
// "gL[13].SpotPower" = 6.6875
// "gL[14].Strength" = [0.95703125, 0.2744140625, 0.21484375]
// "gL[14].FalloffStart" = 2.9794921875
// "gL[14].Direction" = [0.3232421875, -0.398193359375, -0.8583984375]
// "gL[14].FalloffEnd" = 7.837890625
// "gL[14].Position" = [-1.9443359375, 0.810546875, 3.58203125]
// "gL[14].SpotPower" = 15.5625
// "gL[15].Strength" = [0.693359375, 0.3271484375, 0.986328125]
// "gL[15].FalloffStart" = 1.806640625
// "gL[15].Direction" = [0.199951171875, -0.92138671875, -0.333251953125]
// "gL[15].FalloffEnd" = 7.9296875
// "gL[15].Position" = [1.5478515625, -1.076171875, 1.5771484375]
// "gL[15].SpotPower" = 47.75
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
