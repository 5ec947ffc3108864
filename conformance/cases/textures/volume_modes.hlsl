// description = "SampleLevel on a Texture3D (R8G8B8A8_UNORM 8x8x4) with MIN_MAG_MIP_LINEAR, a different address mode per axis"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uvw]
// gen = "texel"
// size = [8, 8, 4]
// range = [-2.0, 3.0]
// [inputs.lod]
// gen = "lod"
// range = [-2.0, 4.0]
// [textures.gTex]
// format = "R8G8B8A8_UNORM"
// size = [8, 8, 4]
// [samplers.s0]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "WRAP"
// AddressV = "MIRROR"
// AddressW = "BORDER"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s1]
// Filter = "MIN_MAG_MIP_POINT"
// AddressU = "MIRROR_ONCE"
// AddressV = "CLAMP"
// AddressW = "WRAP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.01174"
// source = "1/255 + 4 x 2^-9 (3 linear axes + a mip blend; D3D11.3 7.18.16.1, 8-bit UNORM on llvmpipe)"
Texture3D gTex : register(t0);
SamplerState s0 : register(s0);
SamplerState s1 : register(s1);

void F(float3 uvw, float lod, out float4 tri, out float4 pt)
{
    tri = gTex.SampleLevel(s0, uvw, lod);
    pt = gTex.SampleLevel(s1, uvw, lod);
}
