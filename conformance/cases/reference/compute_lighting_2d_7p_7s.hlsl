// description = """
// ComputeLighting with 2 directional, 7 point and 7 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "2", NUM_POINT_LIGHTS = "7", NUM_SPOT_LIGHTS = "7" }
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
// kwargs = { num_dir = 2, num_point = 7, num_spot = 7 }
// [uniforms]
// "gL[0].Strength" = [0.298828125, 0.779296875, 0.796875]
// "gL[0].FalloffStart" = 1.5087890625
// "gL[0].Direction" = [-0.32666015625, -0.279541015625, -0.90283203125]
// "gL[0].FalloffEnd" = 11.759765625
// "gL[0].Position" = [3.72265625, -2.5224609375, 1.4482421875]
// "gL[0].SpotPower" = 46.0
// "gL[1].Strength" = [0.2109375, 0.908203125, 0.953125]
// "gL[1].FalloffStart" = 1.6787109375
// "gL[1].Direction" = [0.11279296875, -0.8037109375, -0.584228515625]
// "gL[1].FalloffEnd" = 9.486328125
// "gL[1].Position" = [2.658203125, 1.994140625, 1.2119140625]
// "gL[1].SpotPower" = 4.5625
// "gL[2].Strength" = [0.693359375, 0.2080078125, 0.537109375]
// "gL[2].FalloffStart" = 1.4912109375
// "gL[2].Direction" = [-0.109375, -0.887939453125, 0.44677734375]
// "gL[2].FalloffEnd" = 8.689453125
// "gL[2].Position" = [-3.841796875, -2.5908203125, -2.490234375]
// "gL[2].SpotPower" = 14.8125
// "gL[3].Strength" = [0.263671875, 0.5478515625, 0.171875]
// "gL[3].FalloffStart" = 2.0537109375
// "gL[3].Direction" = [0.39111328125, -0.536865234375, -0.74755859375]
// "gL[3].FalloffEnd" = 7.53125
// "gL[3].Position" = [-0.462890625, 1.3046875, -3.611328125]
// "gL[3].SpotPower" = 29.3125
// "gL[4].Strength" = [0.3798828125, 0.8046875, 0.4326171875]
// "gL[4].FalloffStart" = 2.2939453125
// "gL[4].Direction" = [-0.703125, -0.525390625, 0.479248046875]
// "gL[4].FalloffEnd" = 7.4951171875
// "gL[4].Position" = [0.1533203125, -1.34765625, -0.4755859375]
// "gL[4].SpotPower" = 46.625
// "gL[5].Strength" = [0.59765625, 0.2998046875, 0.876953125]
// "gL[5].FalloffStart" = 2.7109375
// "gL[5].Direction" = [-0.421142578125, -0.906982421875, -0.0126953125]
// "gL[5].FalloffEnd" = 9.609375
// "gL[5].Position" = [-0.583984375, -2.2216796875, -3.9443359375]
// "gL[5].SpotPower" = 6.625
// "gL[6].Strength" = [0.5400390625, 0.6435546875, 0.341796875]
// "gL[6].FalloffStart" = 2.6103515625
// "gL[6].Direction" = [0.08544921875, -0.99560546875, 0.036865234375]
// "gL[6].FalloffEnd" = 9.474609375
// "gL[6].Position" = [-2.8125, 3.1005859375, -1.5732421875]
// "gL[6].SpotPower" = 26.0625
// "gL[7].Strength" = [0.4140625, 0.599609375, 0.1015625]
// "gL[7].FalloffStart" = 2.7333984375
// "gL[7].Direction" = [0.54296875, -0.39111328125, -0.7431640625]
// "gL[7].FalloffEnd" = 11.5048828125
// "gL[7].Position" = [-3.6728515625, 3.7685546875, 0.3994140625]
// "gL[7].SpotPower" = 31.1875
// "gL[8].Strength" = [0.7744140625, 0.7333984375, 0.775390625]
// "gL[8].FalloffStart" = 1.060546875
// "gL[8].Direction" = [-0.640380859375, -0.47119140625, 0.6064453125]
// "gL[8].FalloffEnd" = 7.2314453125
// "gL[8].Position" = [-3.484375, -1.291015625, -2.3984375]
// "gL[8].SpotPower" = 38.5625
// "gL[9].Strength" = [0.748046875, 0.267578125, 0.9521484375]
// "gL[9].FalloffStart" = 1.705078125
// "gL[9].Direction" = [0.27783203125, -0.95751953125, 0.07666015625]
// "gL[9].FalloffEnd" = 6.423828125
// "gL[9].Position" = [0.4326171875, -0.6962890625, 3.34765625]
// "gL[9].SpotPower" = 30.25
// "gL[10].Strength" = [0.763671875, 0.783203125, 0.7421875]
// "gL[10].FalloffStart" = 1.76171875
// "gL[10].Direction" = [0.0146484375, -0.963134765625, 0.268798828125]
// "gL[10].FalloffEnd" = 10.31640625
// "gL[10].Position" = [2.759765625, -3.4541015625, -0.7548828125]
// "gL[10].SpotPower" = 38.1875
// "gL[11].Strength" = [0.87109375, 0.880859375, 0.94921875]
// "gL[11].FalloffStart" = 2.353515625
// "gL[11].Direction" = [0.24072265625, -0.665283203125, -0.706787109375]
// "gL[11].FalloffEnd" = 9.3154296875
// "gL[11].Position" = [0.4814453125, -3.7470703125, 1.6455078125]
// "gL[11].SpotPower" = 46.4375
// "gL[12].Strength" = [0.33203125, 0.259765625, 0.10546875]
// "gL[12].FalloffStart" = 0.880859375
// "gL[12].Direction" = [-0.478515625, -0.290771484375, 0.828369140625]
// "gL[12].FalloffEnd" = 7.8671875
// "gL[12].Position" = [-2.126953125, 1.00390625, 1.94140625]
// "gL[12].SpotPower" = 30.75
// "gL[13].Strength" = [0.578125, 0.642578125, 0.7890625]
// "gL[13].FalloffStart" = 0.822265625
// "gL[13].Direction" = [-0.289794921875, -0.915771484375, 0.278076171875]
// "gL[13].FalloffEnd" = 10.9755859375
// "gL[13].Position" = [0.29296875, 3.4638671875, 2.58984375]
// "gL[13].SpotPower" = 4.1875
// "gL[14].Strength" = [0.2353515625, 0.4306640625, 0.1904296875]
// "gL[14].FalloffStart" = 1.296875
// "gL[14].Direction" = [0.89697265625, -0.32861328125, 0.2958984375]
// "gL[14].FalloffEnd" = 9.2109375
// "gL[14].Position" = [0.560546875, 3.6201171875, 0.2744140625]
// "gL[14].SpotPower" = 9.6875
// "gL[15].Strength" = [0.3916015625, 0.9931640625, 0.6181640625]
// "gL[15].FalloffStart" = 2.7177734375
// "gL[15].Direction" = [0.911865234375, -0.39599609375, -0.1083984375]
// "gL[15].FalloffEnd" = 9.705078125
// "gL[15].Position" = [-1.0712890625, 0.1279296875, -0.5888671875]
// "gL[15].SpotPower" = 21.0625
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
