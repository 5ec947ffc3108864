// description = """
// ComputeLighting with 0 directional, 0 point and 16 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "16" }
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
// kwargs = { num_dir = 0, num_point = 0, num_spot = 16 }
// [uniforms]
// "gL[0].Strength" = [0.4287109375, 0.451171875, 0.4140625]
// "gL[0].FalloffStart" = 1.900390625
// "gL[0].Direction" = [0.4892578125, -0.7021484375, -0.517333984375]
// "gL[0].FalloffEnd" = 8.95703125
// "gL[0].Position" = [-0.251953125, 3.2646484375, -0.181640625]
// "gL[0].SpotPower" = 25.375
// "gL[1].Strength" = [0.6484375, 0.6181640625, 0.2626953125]
// "gL[1].FalloffStart" = 1.966796875
// "gL[1].Direction" = [-0.39697265625, -0.314453125, 0.8623046875]
// "gL[1].FalloffEnd" = 7.994140625
// "gL[1].Position" = [-1.6611328125, 0.919921875, 2.5009765625]
// "gL[1].SpotPower" = 36.1875
// "gL[2].Strength" = [0.6796875, 0.2646484375, 0.310546875]
// "gL[2].FalloffStart" = 1.9521484375
// "gL[2].Direction" = [-0.289306640625, -0.673828125, -0.6796875]
// "gL[2].FalloffEnd" = 8.015625
// "gL[2].Position" = [2.4931640625, -0.98828125, 2.9111328125]
// "gL[2].SpotPower" = 26.875
// "gL[3].Strength" = [0.859375, 0.6259765625, 0.78515625]
// "gL[3].FalloffStart" = 0.99609375
// "gL[3].Direction" = [0.970703125, -0.2373046875, 0.0380859375]
// "gL[3].FalloffEnd" = 8.615234375
// "gL[3].Position" = [-2.6982421875, -2.6279296875, -2.6552734375]
// "gL[3].SpotPower" = 36.375
// "gL[4].Strength" = [0.125, 0.9111328125, 0.45703125]
// "gL[4].FalloffStart" = 2.9619140625
// "gL[4].Direction" = [-0.370361328125, -0.885009765625, -0.281982421875]
// "gL[4].FalloffEnd" = 10.2421875
// "gL[4].Position" = [-2.58203125, -3.6875, 2.7578125]
// "gL[4].SpotPower" = 23.875
// "gL[5].Strength" = [0.5556640625, 0.291015625, 0.384765625]
// "gL[5].FalloffStart" = 1.181640625
// "gL[5].Direction" = [-0.09228515625, -0.9951171875, 0.032958984375]
// "gL[5].FalloffEnd" = 9.60546875
// "gL[5].Position" = [1.234375, 2.5185546875, 1.14453125]
// "gL[5].SpotPower" = 4.5625
// "gL[6].Strength" = [0.1904296875, 0.7060546875, 0.4921875]
// "gL[6].FalloffStart" = 2.1982421875
// "gL[6].Direction" = [0.386474609375, -0.539306640625, -0.748291015625]
// "gL[6].FalloffEnd" = 10.697265625
// "gL[6].Position" = [1.1220703125, 3.025390625, -2.9716796875]
// "gL[6].SpotPower" = 39.125
// "gL[7].Strength" = [0.689453125, 0.3466796875, 0.8896484375]
// "gL[7].FalloffStart" = 1.3095703125
// "gL[7].Direction" = [0.076171875, -0.955810546875, -0.283935546875]
// "gL[7].FalloffEnd" = 7.1875
// "gL[7].Position" = [-2.736328125, 0.9912109375, -3.2822265625]
// "gL[7].SpotPower" = 4.5625
// "gL[8].Strength" = [0.462890625, 0.4443359375, 0.8115234375]
// "gL[8].FalloffStart" = 2.0859375
// "gL[8].Direction" = [0.10888671875, -0.368408203125, -0.92333984375]
// "gL[8].FalloffEnd" = 9.6279296875
// "gL[8].Position" = [-3.453125, 3.107421875, -0.21484375]
// "gL[8].SpotPower" = 40.25
// "gL[9].Strength" = [0.1015625, 0.767578125, 0.166015625]
// "gL[9].FalloffStart" = 2.474609375
// "gL[9].Direction" = [-0.96875, -0.213623046875, -0.126953125]
// "gL[9].FalloffEnd" = 10.2109375
// "gL[9].Position" = [-1.2421875, -3.8935546875, -3.9912109375]
// "gL[9].SpotPower" = 45.8125
// "gL[10].Strength" = [0.3447265625, 0.2392578125, 0.5986328125]
// "gL[10].FalloffStart" = 1.4541015625
// "gL[10].Direction" = [-0.60986328125, -0.78515625, -0.1083984375]
// "gL[10].FalloffEnd" = 7.6865234375
// "gL[10].Position" = [2.283203125, 1.041015625, -3.7490234375]
// "gL[10].SpotPower" = 15.4375
// "gL[11].Strength" = [0.5302734375, 0.451171875, 0.560546875]
// "gL[11].FalloffStart" = 1.8720703125
// "gL[11].Direction" = [0.59033203125, -0.36279296875, 0.720947265625]
// "gL[11].FalloffEnd" = 8.203125
// "gL[11].Position" = [-2.458984375, 0.61328125, -3.46875]
// "gL[11].SpotPower" = 3.0625
// "gL[12].Strength" = [0.6142578125, 0.693359375, 0.57421875]
// "gL[12].FalloffStart" = 2.1845703125
// "gL[12].Direction" = [-0.664306640625, -0.456298828125, -0.592041015625]
// "gL[12].FalloffEnd" = 7.11328125
// "gL[12].Position" = [-3.275390625, -0.0830078125, 2.0361328125]
// "gL[12].SpotPower" = 37.1875
// "gL[13].Strength" = [0.1005859375, 0.8330078125, 0.7412109375]
// "gL[13].FalloffStart" = 0.8544921875
// "gL[13].Direction" = [-0.737548828125, -0.66796875, -0.1005859375]
// "gL[13].FalloffEnd" = 7.8369140625
// "gL[13].Position" = [-3.3896484375, -2.826171875, -3.8037109375]
// "gL[13].SpotPower" = 7.0
// "gL[14].Strength" = [0.34375, 0.8115234375, 0.6923828125]
// "gL[14].FalloffStart" = 1.88671875
// "gL[14].Direction" = [0.862548828125, -0.317626953125, 0.393798828125]
// "gL[14].FalloffEnd" = 6.6494140625
// "gL[14].Position" = [-2.3583984375, 1.662109375, -3.51171875]
// "gL[14].SpotPower" = 32.4375
// "gL[15].Strength" = [0.8681640625, 0.318359375, 0.759765625]
// "gL[15].FalloffStart" = 1.625
// "gL[15].Direction" = [0.443115234375, -0.7392578125, 0.5068359375]
// "gL[15].FalloffEnd" = 6.2978515625
// "gL[15].Position" = [-1.4990234375, 0.54296875, 2.638671875]
// "gL[15].SpotPower" = 46.0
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
