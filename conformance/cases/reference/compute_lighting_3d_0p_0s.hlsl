// description = """
// ComputeLighting with 3 directional, 0 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "3", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "0" }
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
// args = ["mat", "pos", "normal", "toEye", "gL[0]", "gL[1]", "gL[2]"]
// kwargs = { num_dir = 3, num_point = 0, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.4248046875, 0.453125, 0.701171875]
// "gL[0].FalloffStart" = 0.51171875
// "gL[0].Direction" = [-0.31201171875, -0.948486328125, 0.0546875]
// "gL[0].FalloffEnd" = 9.2470703125
// "gL[0].Position" = [1.240234375, -2.9072265625, 3.33203125]
// "gL[0].SpotPower" = 22.0
// "gL[1].Strength" = [0.3779296875, 0.2626953125, 0.66015625]
// "gL[1].FalloffStart" = 0.5087890625
// "gL[1].Direction" = [-0.157470703125, -0.5126953125, -0.843994140625]
// "gL[1].FalloffEnd" = 8.234375
// "gL[1].Position" = [3.71875, -3.486328125, -2.2109375]
// "gL[1].SpotPower" = 45.0625
// "gL[2].Strength" = [0.111328125, 0.8291015625, 0.4931640625]
// "gL[2].FalloffStart" = 2.5751953125
// "gL[2].Direction" = [0.633544921875, -0.6142578125, 0.470458984375]
// "gL[2].FalloffEnd" = 8.1630859375
// "gL[2].Position" = [1.458984375, -3.9072265625, -3.82421875]
// "gL[2].SpotPower" = 7.875
// "gL[3].Strength" = [0.3291015625, 0.625, 0.646484375]
// "gL[3].FalloffStart" = 2.9951171875
// "gL[3].Direction" = [0.71875, -0.69384765625, -0.0439453125]
// "gL[3].FalloffEnd" = 6.5361328125
// "gL[3].Position" = [3.298828125, 3.3076171875, -0.5908203125]
// "gL[3].SpotPower" = 34.8125
// "gL[4].Strength" = [0.1630859375, 0.9169921875, 0.4423828125]
// "gL[4].FalloffStart" = 0.7177734375
// "gL[4].Direction" = [0.588623046875, -0.544677734375, -0.597412109375]
// "gL[4].FalloffEnd" = 7.4267578125
// "gL[4].Position" = [-1.2890625, -2.27734375, 3.5712890625]
// "gL[4].SpotPower" = 21.875
// "gL[5].Strength" = [0.7978515625, 0.8583984375, 0.6337890625]
// "gL[5].FalloffStart" = 1.478515625
// "gL[5].Direction" = [-0.4814453125, -0.60791015625, -0.63134765625]
// "gL[5].FalloffEnd" = 8.4736328125
// "gL[5].Position" = [2.5830078125, 1.6904296875, -3.5537109375]
// "gL[5].SpotPower" = 37.0
// "gL[6].Strength" = [0.568359375, 0.29296875, 0.482421875]
// "gL[6].FalloffStart" = 2.3330078125
// "gL[6].Direction" = [0.966064453125, -0.248046875, -0.073486328125]
// "gL[6].FalloffEnd" = 7.5126953125
// "gL[6].Position" = [3.6689453125, -2.8974609375, 1.435546875]
// "gL[6].SpotPower" = 31.1875
// "gL[7].Strength" = [0.3193359375, 0.8046875, 0.6923828125]
// "gL[7].FalloffStart" = 0.568359375
// "gL[7].Direction" = [-0.5361328125, -0.843994140625, 0.009521484375]
// "gL[7].FalloffEnd" = 8.15625
// "gL[7].Position" = [1.828125, -2.53125, -0.3623046875]
// "gL[7].SpotPower" = 11.875
// "gL[8].Strength" = [0.818359375, 0.783203125, 0.8720703125]
// "gL[8].FalloffStart" = 2.51953125
// "gL[8].Direction" = [0.816162109375, -0.275634765625, 0.5078125]
// "gL[8].FalloffEnd" = 6.224609375
// "gL[8].Position" = [2.90625, 1.9326171875, 0.951171875]
// "gL[8].SpotPower" = 38.125
// "gL[9].Strength" = [0.94140625, 0.6025390625, 0.2861328125]
// "gL[9].FalloffStart" = 1.9443359375
// "gL[9].Direction" = [-0.45654296875, -0.814697265625, 0.357421875]
// "gL[9].FalloffEnd" = 10.2109375
// "gL[9].Position" = [1.400390625, 3.0380859375, 0.59765625]
// "gL[9].SpotPower" = 33.9375
// "gL[10].Strength" = [0.77734375, 0.25, 0.2529296875]
// "gL[10].FalloffStart" = 2.982421875
// "gL[10].Direction" = [0.4931640625, -0.638427734375, 0.5908203125]
// "gL[10].FalloffEnd" = 11.2001953125
// "gL[10].Position" = [-3.908203125, 3.03515625, -0.6181640625]
// "gL[10].SpotPower" = 36.4375
// "gL[11].Strength" = [0.4111328125, 0.4306640625, 0.1875]
// "gL[11].FalloffStart" = 1.9140625
// "gL[11].Direction" = [-0.155517578125, -0.692626953125, 0.704345703125]
// "gL[11].FalloffEnd" = 8.095703125
// "gL[11].Position" = [3.4189453125, -1.4052734375, 0.66796875]
// "gL[11].SpotPower" = 15.1875
// "gL[12].Strength" = [0.8603515625, 0.9052734375, 0.654296875]
// "gL[12].FalloffStart" = 0.857421875
// "gL[12].Direction" = [0.01416015625, -0.512451171875, -0.858642578125]
// "gL[12].FalloffEnd" = 9.587890625
// "gL[12].Position" = [2.4267578125, 0.6669921875, 1.4716796875]
// "gL[12].SpotPower" = 13.9375
// "gL[13].Strength" = [0.5361328125, 0.7265625, 0.1005859375]
// "gL[13].FalloffStart" = 2.6337890625
// "gL[13].Direction" = [0.47509765625, -0.35791015625, -0.803955078125]
// "gL[13].FalloffEnd" = 10.8017578125
// "gL[13].Position" = [2.599609375, -1.34765625, 0.271484375]
// "gL[13].SpotPower" = 42.0625
// "gL[14].Strength" = [0.779296875, 0.87890625, 0.853515625]
// "gL[14].FalloffStart" = 1.1494140625
// "gL[14].Direction" = [0.17578125, -0.76416015625, -0.62060546875]
// "gL[14].FalloffEnd" = 7.2158203125
// "gL[14].Position" = [2.12890625, -2.1982421875, 3.4658203125]
// "gL[14].SpotPower" = 36.5625
// "gL[15].Strength" = [0.521484375, 0.8935546875, 0.8681640625]
// "gL[15].FalloffStart" = 0.9287109375
// "gL[15].Direction" = [0.57568359375, -0.74951171875, 0.3271484375]
// "gL[15].FalloffEnd" = 7.6533203125
// "gL[15].Position" = [-3.9375, -0.7998046875, 1.291015625]
// "gL[15].SpotPower" = 40.875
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
