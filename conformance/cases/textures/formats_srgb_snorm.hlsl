// description = "SampleLevel of R8G8B8A8_UNORM_SRGB (decoded with the spec's piecewise sRGB curve before filtering, 3.2.3.7) and R8G8B8A8_SNORM (the two codes of -1, 3.2.3.3) textures"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 8
// range = [-1.0, 2.0]
// [inputs.lod]
// gen = "lod"
// range = [-1.0, 4.0]
// [textures.gSrgb]
// format = "R8G8B8A8_UNORM_SRGB"
// size = [8, 8]
// [textures.gSnorm]
// format = "R8G8B8A8_SNORM"
// size = [8, 8]
// [samplers.s0]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "WRAP"
// AddressV = "BORDER"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.01373"
// source = "1/127 (8-bit SNORM filtered in 8 bits on llvmpipe) + 3 x 2^-9 x spread (7.18.16.1); spread 2 for SNORM"
Texture2D gSrgb : register(t0);
Texture2D gSnorm : register(t1);
SamplerState s0 : register(s0);

void F(float2 uv, float lod, out float4 srgb, out float4 sn)
{
    srgb = gSrgb.SampleLevel(s0, uv, lod);
    sn = gSnorm.SampleLevel(s0, uv, lod);
}
