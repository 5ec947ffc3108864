// description = """
// ComputeLighting with 0 directional, 4 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "4", NUM_SPOT_LIGHTS = "0" }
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
// args = ["mat", "pos", "normal", "toEye", "gL[0]", "gL[1]", "gL[2]", "gL[3]"]
// kwargs = { num_dir = 0, num_point = 4, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.3740234375, 0.609375, 0.3115234375]
// "gL[0].FalloffStart" = 1.4248046875
// "gL[0].Direction" = [0.231689453125, -0.41357421875, 0.880615234375]
// "gL[0].FalloffEnd" = 10.689453125
// "gL[0].Position" = [0.84375, 1.3310546875, -0.9814453125]
// "gL[0].SpotPower" = 10.6875
// "gL[1].Strength" = [0.4345703125, 0.8095703125, 0.3662109375]
// "gL[1].FalloffStart" = 2.501953125
// "gL[1].Direction" = [-0.611083984375, -0.548095703125, 0.5712890625]
// "gL[1].FalloffEnd" = 8.4697265625
// "gL[1].Position" = [0.5234375, -1.880859375, 0.826171875]
// "gL[1].SpotPower" = 31.625
// "gL[2].Strength" = [0.73828125, 0.9658203125, 0.576171875]
// "gL[2].FalloffStart" = 1.431640625
// "gL[2].Direction" = [-0.5849609375, -0.710205078125, -0.3916015625]
// "gL[2].FalloffEnd" = 8.32421875
// "gL[2].Position" = [1.69921875, 0.759765625, -1.12109375]
// "gL[2].SpotPower" = 18.4375
// "gL[3].Strength" = [0.5595703125, 0.7216796875, 0.1513671875]
// "gL[3].FalloffStart" = 1.9150390625
// "gL[3].Direction" = [-0.68359375, -0.5693359375, -0.45654296875]
// "gL[3].FalloffEnd" = 9.0869140625
// "gL[3].Position" = [2.0654296875, 2.1083984375, 3.0654296875]
// "gL[3].SpotPower" = 20.0625
// "gL[4].Strength" = [0.1376953125, 0.705078125, 0.32421875]
// "gL[4].FalloffStart" = 1.7392578125
// "gL[4].Direction" = [-0.397216796875, -0.917724609375, -0.0078125]
// "gL[4].FalloffEnd" = 6.732421875
// "gL[4].Position" = [-2.025390625, 3.6826171875, -0.5]
// "gL[4].SpotPower" = 13.6875
// "gL[5].Strength" = [0.3681640625, 0.6474609375, 0.5263671875]
// "gL[5].FalloffStart" = 1.7607421875
// "gL[5].Direction" = [-0.547119140625, -0.766845703125, 0.335693359375]
// "gL[5].FalloffEnd" = 7.31640625
// "gL[5].Position" = [3.7197265625, 2.9052734375, 3.3515625]
// "gL[5].SpotPower" = 33.125
// "gL[6].Strength" = [0.609375, 0.603515625, 0.466796875]
// "gL[6].FalloffStart" = 1.369140625
// "gL[6].Direction" = [0.722900390625, -0.23486328125, 0.649658203125]
// "gL[6].FalloffEnd" = 8.3369140625
// "gL[6].Position" = [-1.5361328125, -2.7734375, -0.896484375]
// "gL[6].SpotPower" = 17.6875
// "gL[7].Strength" = [0.796875, 0.4189453125, 0.708984375]
// "gL[7].FalloffStart" = 1.921875
// "gL[7].Direction" = [-0.333251953125, -0.7333984375, 0.592529296875]
// "gL[7].FalloffEnd" = 9.0849609375
// "gL[7].Position" = [1.728515625, 1.1865234375, -1.7607421875]
// "gL[7].SpotPower" = 27.125
// "gL[8].Strength" = [0.8681640625, 0.3076171875, 0.6962890625]
// "gL[8].FalloffStart" = 2.3525390625
// "gL[8].Direction" = [0.9609375, -0.274169921875, -0.038818359375]
// "gL[8].FalloffEnd" = 6.73828125
// "gL[8].Position" = [1.5390625, 1.82421875, -0.271484375]
// "gL[8].SpotPower" = 24.5625
// "gL[9].Strength" = [0.6953125, 0.4384765625, 0.4873046875]
// "gL[9].FalloffStart" = 0.900390625
// "gL[9].Direction" = [-0.14404296875, -0.782470703125, 0.60595703125]
// "gL[9].FalloffEnd" = 10.5751953125
// "gL[9].Position" = [-2.6318359375, 0.5029296875, 0.2626953125]
// "gL[9].SpotPower" = 20.25
// "gL[10].Strength" = [0.7158203125, 0.8779296875, 0.478515625]
// "gL[10].FalloffStart" = 2.2900390625
// "gL[10].Direction" = [-0.899169921875, -0.2548828125, -0.35595703125]
// "gL[10].FalloffEnd" = 10.58984375
// "gL[10].Position" = [-2.1611328125, -3.1787109375, -0.064453125]
// "gL[10].SpotPower" = 28.125
// "gL[11].Strength" = [0.412109375, 0.5888671875, 0.8623046875]
// "gL[11].FalloffStart" = 2.142578125
// "gL[11].Direction" = [0.4111328125, -0.88037109375, -0.236083984375]
// "gL[11].FalloffEnd" = 7.9580078125
// "gL[11].Position" = [1.904296875, 2.732421875, -1.11328125]
// "gL[11].SpotPower" = 10.1875
// "gL[12].Strength" = [0.7177734375, 0.8515625, 0.7900390625]
// "gL[12].FalloffStart" = 0.5478515625
// "gL[12].Direction" = [-0.430908203125, -0.812255859375, -0.39306640625]
// "gL[12].FalloffEnd" = 6.70703125
// "gL[12].Position" = [0.943359375, 2.0615234375, 2.3828125]
// "gL[12].SpotPower" = 8.625
// "gL[13].Strength" = [0.212890625, 0.1044921875, 0.37109375]
// "gL[13].FalloffStart" = 0.798828125
// "gL[13].Direction" = [0.33056640625, -0.936279296875, 0.119384765625]
// "gL[13].FalloffEnd" = 8.7490234375
// "gL[13].Position" = [3.9169921875, -2.0087890625, -2.3125]
// "gL[13].SpotPower" = 42.875
// "gL[14].Strength" = [1.0, 0.912109375, 0.5654296875]
// "gL[14].FalloffStart" = 2.4736328125
// "gL[14].Direction" = [0.24951171875, -0.309814453125, -0.91748046875]
// "gL[14].FalloffEnd" = 11.2421875
// "gL[14].Position" = [-2.130859375, 0.7529296875, 1.10546875]
// "gL[14].SpotPower" = 22.4375
// "gL[15].Strength" = [0.7275390625, 0.1708984375, 0.1962890625]
// "gL[15].FalloffStart" = 2.8701171875
// "gL[15].Direction" = [0.489013671875, -0.265380859375, -0.830810546875]
// "gL[15].FalloffEnd" = 7.962890625
// "gL[15].Position" = [-1.2783203125, 3.0595703125, -2.0341796875]
// "gL[15].SpotPower" = 4.3125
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
