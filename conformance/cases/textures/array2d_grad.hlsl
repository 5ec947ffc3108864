// description = "SampleGrad (axis-aligned gradients) and SampleLevel with a texel offset on a Texture2DArray (R16G16B16A16_FLOAT 16x16, 4 layers)"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 16
// range = [-1.0, 2.0]
// [inputs.layer]
// gen = "uniform"
// range = [0.0, 3.0]
// [inputs.g]
// gen = "uniform"
// range = [0.002, 0.3]
// [textures.gTex]
// format = "R16G16B16A16_FLOAT"
// size = [16, 16]
// layers = 4
// [samplers.s0]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "WRAP"
// AddressV = "MIRROR"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.05200"
// source = "3 x 2^-9 (7.18.16.1) + 2^-10 (half texels) + 0.045 x spread 1: llvmpipe's LOD from gradients is within 0.043 of log2 (measured, tests/test_texture_gl.py::test_lod_from_gradients)"
Texture2DArray gTex : register(t0);
SamplerState s0 : register(s0);

void F(float2 uv, float layer, float g, out float4 grad, out float4 shifted)
{
    float3 p = float3(uv, floor(layer) + 0.25);
    grad = gTex.SampleGrad(s0, p, float2(g, 0.0), float2(0.0, g * 0.5));
    shifted = gTex.SampleLevel(s0, p, 1.25, int2(-2, 3));
}
