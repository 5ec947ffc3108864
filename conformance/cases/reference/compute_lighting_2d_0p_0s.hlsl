// description = """
// ComputeLighting with 2 directional, 0 point and 0 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "2", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "0" }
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
// args = ["mat", "pos", "normal", "toEye", "gL[0]", "gL[1]"]
// kwargs = { num_dir = 2, num_point = 0, num_spot = 0 }
// [uniforms]
// "gL[0].Strength" = [0.958984375, 0.6552734375, 0.1884765625]
// "gL[0].FalloffStart" = 2.3837890625
// "gL[0].Direction" = [0.353759765625, -0.725341796875, -0.59033203125]
// "gL[0].FalloffEnd" = 11.5185546875
// "gL[0].Position" = [3.0703125, -0.1123046875, -2.8984375]
// "gL[0].SpotPower" = 11.3125
// "gL[1].Strength" = [0.6474609375, 0.505859375, 0.33203125]
// "gL[1].FalloffStart" = 1.634765625
// "gL[1].Direction" = [-0.805908203125, -0.425537109375, -0.411376953125]
// "gL[1].FalloffEnd" = 10.580078125
// "gL[1].Position" = [-0.9716796875, -3.72265625, -3.03515625]
// "gL[1].SpotPower" = 40.25
// "gL[2].Strength" = [0.1328125, 0.705078125, 0.45703125]
// "gL[2].FalloffStart" = 1.7001953125
// "gL[2].Direction" = [-0.659912109375, -0.60498046875, 0.44580078125]
// "gL[2].FalloffEnd" = 9.51171875
// "gL[2].Position" = [3.7177734375, 3.55078125, -1.572265625]
// "gL[2].SpotPower" = 19.3125
// "gL[3].Strength" = [0.6787109375, 0.8291015625, 0.8095703125]
// "gL[3].FalloffStart" = 1.951171875
// "gL[3].Direction" = [-0.378662109375, -0.199462890625, 0.90380859375]
// "gL[3].FalloffEnd" = 7.076171875
// "gL[3].Position" = [-3.6328125, -1.7080078125, 0.9580078125]
// "gL[3].SpotPower" = 28.4375
// "gL[4].Strength" = [0.38671875, 0.2763671875, 0.6162109375]
// "gL[4].FalloffStart" = 0.833984375
// "gL[4].Direction" = [0.458740234375, -0.41650390625, 0.784912109375]
// "gL[4].FalloffEnd" = 11.2841796875
// "gL[4].Position" = [-3.6162109375, -3.26171875, 3.7001953125]
// "gL[4].SpotPower" = 24.75
// "gL[5].Strength" = [0.802734375, 0.1337890625, 0.6865234375]
// "gL[5].FalloffStart" = 2.7490234375
// "gL[5].Direction" = [0.296630859375, -0.954833984375, 0.009765625]
// "gL[5].FalloffEnd" = 6.9453125
// "gL[5].Position" = [-1.8408203125, 3.1953125, -1.0908203125]
// "gL[5].SpotPower" = 33.125
// "gL[6].Strength" = [0.822265625, 0.119140625, 0.994140625]
// "gL[6].FalloffStart" = 2.7568359375
// "gL[6].Direction" = [-0.333984375, -0.3837890625, 0.86083984375]
// "gL[6].FalloffEnd" = 10.9365234375
// "gL[6].Position" = [-0.306640625, -2.072265625, -0.56640625]
// "gL[6].SpotPower" = 36.875
// "gL[7].Strength" = [0.40234375, 0.6611328125, 0.1826171875]
// "gL[7].FalloffStart" = 2.56640625
// "gL[7].Direction" = [0.810791015625, -0.585205078125, 0.00048828125]
// "gL[7].FalloffEnd" = 11.1103515625
// "gL[7].Position" = [3.6708984375, 0.7568359375, 3.294921875]
// "gL[7].SpotPower" = 19.875
// "gL[8].Strength" = [0.7353515625, 0.7509765625, 0.673828125]
// "gL[8].FalloffStart" = 1.9140625
// "gL[8].Direction" = [-0.62353515625, -0.773193359375, -0.114501953125]
// "gL[8].FalloffEnd" = 10.185546875
// "gL[8].Position" = [-0.76953125, -1.37109375, -2.490234375]
// "gL[8].SpotPower" = 25.0625
// "gL[9].Strength" = [0.474609375, 0.2265625, 0.25390625]
// "gL[9].FalloffStart" = 2.478515625
// "gL[9].Direction" = [-0.341552734375, -0.7216796875, -0.602294921875]
// "gL[9].FalloffEnd" = 7.7109375
// "gL[9].Position" = [-3.5419921875, 1.4912109375, 0.0771484375]
// "gL[9].SpotPower" = 35.0625
// "gL[10].Strength" = [0.8515625, 0.294921875, 0.86328125]
// "gL[10].FalloffStart" = 1.6669921875
// "gL[10].Direction" = [0.53662109375, -0.28076171875, 0.795654296875]
// "gL[10].FalloffEnd" = 10.4091796875
// "gL[10].Position" = [-0.3828125, -1.84375, -0.697265625]
// "gL[10].SpotPower" = 39.375
// "gL[11].Strength" = [0.390625, 0.9619140625, 0.5224609375]
// "gL[11].FalloffStart" = 2.185546875
// "gL[11].Direction" = [-0.616455078125, -0.6806640625, -0.39599609375]
// "gL[11].FalloffEnd" = 7.4541015625
// "gL[11].Position" = [0.6552734375, -0.15625, -0.458984375]
// "gL[11].SpotPower" = 22.6875
// "gL[12].Strength" = [0.2685546875, 0.1787109375, 0.2607421875]
// "gL[12].FalloffStart" = 1.8720703125
// "gL[12].Direction" = [-0.4716796875, -0.62060546875, 0.62646484375]
// "gL[12].FalloffEnd" = 11.0927734375
// "gL[12].Position" = [-2.6552734375, 3.26953125, 2.474609375]
// "gL[12].SpotPower" = 29.125
// "gL[13].Strength" = [0.2490234375, 0.296875, 0.431640625]
// "gL[13].FalloffStart" = 2.5009765625
// "gL[13].Direction" = [-0.393310546875, -0.721435546875, 0.570068359375]
// "gL[13].FalloffEnd" = 7.197265625
// "gL[13].Position" = [-1.482421875, -1.21875, 2.7841796875]
// "gL[13].SpotPower" = 15.375
// "gL[14].Strength" = [0.8154296875, 0.703125, 0.2216796875]
// "gL[14].FalloffStart" = 2.330078125
// "gL[14].Direction" = [0.553466796875, -0.794189453125, -0.250732421875]
// "gL[14].FalloffEnd" = 9.6904296875
// "gL[14].Position" = [0.9013671875, 0.66796875, 3.4375]
// "gL[14].SpotPower" = 18.0
// "gL[15].Strength" = [0.4072265625, 0.6875, 0.154296875]
// "gL[15].FalloffStart" = 1.548828125
// "gL[15].Direction" = [-0.5654296875, -0.27490234375, 0.777587890625]
// "gL[15].FalloffEnd" = 8.5810546875
// "gL[15].Position" = [-2.7861328125, 0.6494140625, 0.087890625]
// "gL[15].SpotPower" = 4.625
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
