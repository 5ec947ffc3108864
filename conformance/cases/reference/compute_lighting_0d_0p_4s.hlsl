// description = """
// ComputeLighting with 0 directional, 0 point and 4 spot lights (NUM_*_LIGHTS defines),
// lights from a cbuffer array read in place, shadowFactor (1, 0.75, 0.5) scaling the
// directional lights only; against the float64 oracle oracles.compute_lighting."""
// function = "Lit"
// defines = { NUM_DIR_LIGHTS = "0", NUM_POINT_LIGHTS = "0", NUM_SPOT_LIGHTS = "4" }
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
// kwargs = { num_dir = 0, num_point = 0, num_spot = 4 }
// [uniforms]
// "gL[0].Strength" = [0.4794921875, 0.978515625, 0.65234375]
// "gL[0].FalloffStart" = 2.232421875
// "gL[0].Direction" = [0.01953125, -0.68701171875, 0.726318359375]
// "gL[0].FalloffEnd" = 11.0693359375
// "gL[0].Position" = [-2.3232421875, 1.2041015625, 1.6025390625]
// "gL[0].SpotPower" = 34.875
// "gL[1].Strength" = [0.828125, 0.8603515625, 0.4326171875]
// "gL[1].FalloffStart" = 1.763671875
// "gL[1].Direction" = [0.796875, -0.21826171875, 0.5634765625]
// "gL[1].FalloffEnd" = 8.640625
// "gL[1].Position" = [-2.119140625, -2.9453125, -0.220703125]
// "gL[1].SpotPower" = 35.875
// "gL[2].Strength" = [0.1181640625, 0.23828125, 0.9267578125]
// "gL[2].FalloffStart" = 1.83203125
// "gL[2].Direction" = [0.13623046875, -0.45361328125, -0.880615234375]
// "gL[2].FalloffEnd" = 8.642578125
// "gL[2].Position" = [-0.8837890625, 1.767578125, -0.0810546875]
// "gL[2].SpotPower" = 32.1875
// "gL[3].Strength" = [0.9267578125, 0.5380859375, 0.8173828125]
// "gL[3].FalloffStart" = 1.91015625
// "gL[3].Direction" = [-0.295166015625, -0.20947265625, -0.93212890625]
// "gL[3].FalloffEnd" = 7.30859375
// "gL[3].Position" = [-3.1171875, -3.1181640625, -3.333984375]
// "gL[3].SpotPower" = 41.3125
// "gL[4].Strength" = [0.8544921875, 0.546875, 0.404296875]
// "gL[4].FalloffStart" = 2.7119140625
// "gL[4].Direction" = [0.828125, -0.377685546875, -0.414306640625]
// "gL[4].FalloffEnd" = 11.99609375
// "gL[4].Position" = [-3.9091796875, 1.470703125, 0.6220703125]
// "gL[4].SpotPower" = 14.875
// "gL[5].Strength" = [0.572265625, 0.2763671875, 0.7236328125]
// "gL[5].FalloffStart" = 2.1845703125
// "gL[5].Direction" = [-0.13671875, -0.361572265625, 0.92236328125]
// "gL[5].FalloffEnd" = 6.1875
// "gL[5].Position" = [-2.2900390625, 2.4990234375, 3.7734375]
// "gL[5].SpotPower" = 6.875
// "gL[6].Strength" = [0.59765625, 0.9560546875, 0.7529296875]
// "gL[6].FalloffStart" = 2.6513671875
// "gL[6].Direction" = [-0.692138671875, -0.29931640625, 0.65673828125]
// "gL[6].FalloffEnd" = 7.48828125
// "gL[6].Position" = [-1.3017578125, 3.263671875, 3.2294921875]
// "gL[6].SpotPower" = 26.625
// "gL[7].Strength" = [0.6630859375, 0.8974609375, 0.109375]
// "gL[7].FalloffStart" = 0.9736328125
// "gL[7].Direction" = [0.20263671875, -0.274169921875, 0.940185546875]
// "gL[7].FalloffEnd" = 6.619140625
// "gL[7].Position" = [-2.208984375, -1.8515625, 0.931640625]
// "gL[7].SpotPower" = 12.9375
// "gL[8].Strength" = [0.46875, 0.61328125, 0.6533203125]
// "gL[8].FalloffStart" = 2.947265625
// "gL[8].Direction" = [0.276611328125, -0.951904296875, -0.131103515625]
// "gL[8].FalloffEnd" = 9.6572265625
// "gL[8].Position" = [-2.0693359375, 2.146484375, 1.162109375]
// "gL[8].SpotPower" = 23.375
// "gL[9].Strength" = [0.6376953125, 0.56640625, 0.1953125]
// "gL[9].FalloffStart" = 1.43359375
// "gL[9].Direction" = [-0.31640625, -0.948486328125, 0.012939453125]
// "gL[9].FalloffEnd" = 6.5908203125
// "gL[9].Position" = [-1.515625, -3.2333984375, -2.955078125]
// "gL[9].SpotPower" = 30.9375
// "gL[10].Strength" = [0.5048828125, 0.6064453125, 0.2236328125]
// "gL[10].FalloffStart" = 1.712890625
// "gL[10].Direction" = [0.61572265625, -0.787841796875, -0.00732421875]
// "gL[10].FalloffEnd" = 7.1396484375
// "gL[10].Position" = [1.458984375, 3.439453125, 3.7431640625]
// "gL[10].SpotPower" = 16.1875
// "gL[11].Strength" = [0.6220703125, 0.5947265625, 0.8525390625]
// "gL[11].FalloffStart" = 1.2421875
// "gL[11].Direction" = [-0.837646484375, -0.341552734375, 0.42626953125]
// "gL[11].FalloffEnd" = 9.3896484375
// "gL[11].Position" = [0.07421875, -0.8232421875, 0.3779296875]
// "gL[11].SpotPower" = 45.0625
// "gL[12].Strength" = [0.427734375, 0.5224609375, 0.83984375]
// "gL[12].FalloffStart" = 1.658203125
// "gL[12].Direction" = [-0.919677734375, -0.25341796875, 0.300048828125]
// "gL[12].FalloffEnd" = 10.5908203125
// "gL[12].Position" = [-2.953125, 2.5478515625, -2.416015625]
// "gL[12].SpotPower" = 27.75
// "gL[13].Strength" = [0.994140625, 0.4716796875, 0.787109375]
// "gL[13].FalloffStart" = 1.9658203125
// "gL[13].Direction" = [0.1044921875, -0.26904296875, 0.95751953125]
// "gL[13].FalloffEnd" = 10.8857421875
// "gL[13].Position" = [0.248046875, -0.5546875, -0.4423828125]
// "gL[13].SpotPower" = 3.3125
// "gL[14].Strength" = [0.6015625, 0.41796875, 0.810546875]
// "gL[14].FalloffStart" = 0.6689453125
// "gL[14].Direction" = [-0.271484375, -0.927978515625, 0.255126953125]
// "gL[14].FalloffEnd" = 7.4580078125
// "gL[14].Position" = [-3.3017578125, 2.009765625, 3.705078125]
// "gL[14].SpotPower" = 2.4375
// "gL[15].Strength" = [0.302734375, 0.27734375, 0.3173828125]
// "gL[15].FalloffStart" = 1.5107421875
// "gL[15].Direction" = [-0.164306640625, -0.832275390625, 0.529296875]
// "gL[15].FalloffEnd" = 9.0556640625
// "gL[15].Position" = [-0.22265625, 2.970703125, 2.64453125]
// "gL[15].SpotPower" = 8.1875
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
