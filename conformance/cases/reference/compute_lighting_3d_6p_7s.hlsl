// description = """
// ComputeLighting with 3 directional, 6 point and 7 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "3", NUM_POINT_LIGHTS = "6", NUM_SPOT_LIGHTS = "7" }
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
// kwargs = { num_dir = 3, num_point = 6, num_spot = 7 }
// [uniforms]
// "gL[0].Strength" = [0.4697265625, 0.193359375, 0.73046875]
// "gL[0].FalloffStart" = 1.376953125
// "gL[0].Direction" = [-0.173583984375, -0.977294921875, 0.12109375]
// "gL[0].FalloffEnd" = 9.3642578125
// "gL[0].Position" = [-3.080078125, 0.271484375, 2.271484375]
// "gL[0].SpotPower" = 13.6875
// "gL[1].Strength" = [0.9453125, 0.5693359375, 0.466796875]
// "gL[1].FalloffStart" = 1.01171875
// "gL[1].Direction" = [0.235107421875, -0.789794921875, 0.56640625]
// "gL[1].FalloffEnd" = 8.748046875
// "gL[1].Position" = [0.2666015625, -1.015625, 2.189453125]
// "gL[1].SpotPower" = 34.25
// "gL[2].Strength" = [0.578125, 0.560546875, 0.296875]
// "gL[2].FalloffStart" = 2.4814453125
// "gL[2].Direction" = [0.17333984375, -0.334716796875, 0.92626953125]
// "gL[2].FalloffEnd" = 6.240234375
// "gL[2].Position" = [1.0732421875, 1.630859375, 3.369140625]
// "gL[2].SpotPower" = 4.1875
// "gL[3].Strength" = [0.748046875, 0.3369140625, 0.2041015625]
// "gL[3].FalloffStart" = 2.2548828125
// "gL[3].Direction" = [-0.339111328125, -0.656005859375, 0.67431640625]
// "gL[3].FalloffEnd" = 10.3232421875
// "gL[3].Position" = [-2.0283203125, -3.466796875, -0.8935546875]
// "gL[3].SpotPower" = 12.5
// "gL[4].Strength" = [0.126953125, 0.2724609375, 0.98046875]
// "gL[4].FalloffStart" = 1.84375
// "gL[4].Direction" = [0.648193359375, -0.521240234375, -0.55517578125]
// "gL[4].FalloffEnd" = 6.2890625
// "gL[4].Position" = [3.947265625, -3.3818359375, -2.5703125]
// "gL[4].SpotPower" = 21.125
// "gL[5].Strength" = [0.4814453125, 0.966796875, 0.916015625]
// "gL[5].FalloffStart" = 1.244140625
// "gL[5].Direction" = [0.42724609375, -0.798095703125, -0.425048828125]
// "gL[5].FalloffEnd" = 9.580078125
// "gL[5].Position" = [3.6787109375, 3.2529296875, 1.056640625]
// "gL[5].SpotPower" = 40.5625
// "gL[6].Strength" = [0.9677734375, 0.4599609375, 0.572265625]
// "gL[6].FalloffStart" = 2.876953125
// "gL[6].Direction" = [-0.482177734375, -0.815185546875, 0.32080078125]
// "gL[6].FalloffEnd" = 6.7802734375
// "gL[6].Position" = [1.458984375, 3.4658203125, -0.22265625]
// "gL[6].SpotPower" = 47.875
// "gL[7].Strength" = [0.26953125, 0.3837890625, 0.873046875]
// "gL[7].FalloffStart" = 1.412109375
// "gL[7].Direction" = [0.889892578125, -0.23876953125, 0.388916015625]
// "gL[7].FalloffEnd" = 8.1474609375
// "gL[7].Position" = [-1.744140625, -2.1259765625, 1.2607421875]
// "gL[7].SpotPower" = 28.4375
// "gL[8].Strength" = [0.5205078125, 0.1875, 0.5439453125]
// "gL[8].FalloffStart" = 1.0478515625
// "gL[8].Direction" = [-0.808837890625, -0.536376953125, -0.240966796875]
// "gL[8].FalloffEnd" = 11.3212890625
// "gL[8].Position" = [1.2099609375, 3.625, 0.2392578125]
// "gL[8].SpotPower" = 24.625
// "gL[9].Strength" = [0.234375, 0.3564453125, 0.1064453125]
// "gL[9].FalloffStart" = 2.47265625
// "gL[9].Direction" = [-0.149658203125, -0.866943359375, 0.4755859375]
// "gL[9].FalloffEnd" = 11.6865234375
// "gL[9].Position" = [-1.2861328125, 2.01171875, 0.7216796875]
// "gL[9].SpotPower" = 32.25
// "gL[10].Strength" = [0.4306640625, 0.8349609375, 0.515625]
// "gL[10].FalloffStart" = 1.3251953125
// "gL[10].Direction" = [0.1611328125, -0.982421875, -0.095458984375]
// "gL[10].FalloffEnd" = 10.81640625
// "gL[10].Position" = [-3.412109375, -2.2255859375, 2.048828125]
// "gL[10].SpotPower" = 40.625
// "gL[11].Strength" = [0.90625, 0.77734375, 0.8076171875]
// "gL[11].FalloffStart" = 1.025390625
// "gL[11].Direction" = [-0.83203125, -0.437744140625, -0.3408203125]
// "gL[11].FalloffEnd" = 6.603515625
// "gL[11].Position" = [-0.158203125, 1.4365234375, -1.7236328125]
// "gL[11].SpotPower" = 28.5625
// "gL[12].Strength" = [0.32421875, 0.125, 0.87890625]
// "gL[12].FalloffStart" = 0.68359375
// "gL[12].Direction" = [0.875732421875, -0.2861328125, 0.388671875]
// "gL[12].FalloffEnd" = 11.2236328125
// "gL[12].Position" = [-3.86328125, -3.552734375, 0.716796875]
// "gL[12].SpotPower" = 35.75
// "gL[13].Strength" = [0.6689453125, 0.51171875, 0.17578125]
// "gL[13].FalloffStart" = 2.28125
// "gL[13].Direction" = [-0.639892578125, -0.2685546875, 0.719970703125]
// "gL[13].FalloffEnd" = 6.583984375
// "gL[13].Position" = [0.8701171875, 2.828125, -1.423828125]
// "gL[13].SpotPower" = 28.5
// "gL[14].Strength" = [0.6484375, 0.6337890625, 0.470703125]
// "gL[14].FalloffStart" = 2.6103515625
// "gL[14].Direction" = [0.9267578125, -0.33740234375, 0.16455078125]
// "gL[14].FalloffEnd" = 9.3994140625
// "gL[14].Position" = [2.6279296875, -1.78515625, 1.3564453125]
// "gL[14].SpotPower" = 26.4375
// "gL[15].Strength" = [0.2255859375, 0.150390625, 0.7802734375]
// "gL[15].FalloffStart" = 2.662109375
// "gL[15].Direction" = [0.484375, -0.420654296875, 0.76708984375]
// "gL[15].FalloffEnd" = 9.634765625
// "gL[15].Position" = [-2.6669921875, -2.1064453125, -2.2548828125]
// "gL[15].SpotPower" = 27.5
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
