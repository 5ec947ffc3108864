// description = "SampleLevel on a Texture1DArray (R32_FLOAT, 16 texels, 3 layers) with MIN_MAG_MIP_LINEAR in every address mode; slices rounded half-even and clamped (22.4.15)"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 16
// range = [-2.0, 3.0]
// [inputs.layer]
// gen = "uniform"
// range = [-1.4, 3.4]
// [inputs.lod]
// gen = "lod"
// range = [-2.0, 5.0]
// [textures.gTex]
// format = "R32_FLOAT"
// size = [16]
// layers = 3
// [samplers.s0]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "WRAP"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s1]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "MIRROR"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s2]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "CLAMP"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s3]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "BORDER"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s4]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "MIRROR_ONCE"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.00392"
// source = "1 linear axis + 1 mip blend: 2 x 2^-9 (D3D11.3 7.18.16.1; float32 texels); slices kept 0.25 from ties"
Texture1DArray gTex : register(t0);
SamplerState s0 : register(s0);
SamplerState s1 : register(s1);
SamplerState s2 : register(s2);
SamplerState s3 : register(s3);
SamplerState s4 : register(s4);

void F(float uv, float layer, float lod, out float4 a, out float4 b, out float4 c, out float4 d,
       out float4 e)
{
    float2 p = float2(uv, round(layer * 2.0) * 0.5 + 0.25);
    a = gTex.SampleLevel(s0, p, lod);
    b = gTex.SampleLevel(s1, p, lod);
    c = gTex.SampleLevel(s2, p, lod);
    d = gTex.SampleLevel(s3, p, lod);
    e = gTex.SampleLevel(s4, p, lod);
}
