// description = "SampleLevel on a mipmapped 8x8 R8G8B8A8_UNORM Texture2D with MIN_LINEAR_MAG_MIP_POINT, one sampler per address mode (WRAP, MIRROR, CLAMP, BORDER, MIRROR_ONCE): NumPy (the D3D11.3 reference) and GL agree"
// function = "SampleModes"
// tags = ["textures", "filter", "address"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 8
// range = [-2.0, 3.0]
// [inputs.lod]
// gen = "lod"
// range = [-2.0, 5.0]
// [textures.gTex]
// format = "R8G8B8A8_UNORM"
// size = [8, 8]
// [samplers.sWrap]
// Filter = "MIN_LINEAR_MAG_MIP_POINT"
// AddressU = "WRAP"
// AddressV = "CLAMP"
// [samplers.sMirror]
// Filter = "MIN_LINEAR_MAG_MIP_POINT"
// AddressU = "MIRROR"
// AddressV = "BORDER"
// [samplers.sClamp]
// Filter = "MIN_LINEAR_MAG_MIP_POINT"
// AddressU = "CLAMP"
// AddressV = "MIRROR_ONCE"
// [samplers.sBorder]
// Filter = "MIN_LINEAR_MAG_MIP_POINT"
// AddressU = "BORDER"
// AddressV = "WRAP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.sOnce]
// Filter = "MIN_LINEAR_MAG_MIP_POINT"
// AddressU = "MIRROR_ONCE"
// AddressV = "MIRROR"
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.00783"
// source = "1/255 + 2 x 2^-9: D3D11.3 7.18.16.1: weights and the LOD snap to 8 fractional bits (our reference, nearest: <= 2^-9 per linear axis and per mip blend, times a texel spread <= 1) while llvmpipe uses float weights; 7.18.16.2: 8-bit UNORM filters in 8-bit precision on llvmpipe (1/255, measured: 256 distinct results on a 0..1 ramp); worst measured 22% of this bound (tests/test_texture_gl.py)"
Texture2D gTex : register(t0);
SamplerState sWrap : register(s0);
SamplerState sMirror : register(s1);
SamplerState sClamp : register(s2);
SamplerState sBorder : register(s3);
SamplerState sOnce : register(s4);

void SampleModes(float2 uv, float lod, out float4 wrap, out float4 mirror, out float4 clamp_,
                 out float4 border, out float4 once)
{
    wrap = gTex.SampleLevel(sWrap, uv, lod);
    mirror = gTex.SampleLevel(sMirror, uv, lod);
    clamp_ = gTex.SampleLevel(sClamp, uv, lod);
    border = gTex.SampleLevel(sBorder, uv, lod);
    once = gTex.SampleLevel(sOnce, uv, lod);
}
