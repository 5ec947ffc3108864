// description = "MINIMUM_/MAXIMUM_ (min/max reduction) filters with SampleLevel, point and linear within a level (MIP_POINT): the component-wise min/max of the footprint's texels (D3D11.2 min/max filtering; GL's GL_TEXTURE_REDUCTION_MODE_ARB). MIP_LINEAR is left out: llvmpipe blends the two levels' reductions (docs/textures.md, tests/test_texture_minmax.py)"
// function = "Reduce"
// tags = ["textures", "filter", "reduction"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 8
// range = [-2.0, 3.0]
// gather = true
// [inputs.lod]
// gen = "lod"
// range = [-2.0, 5.0]
// [textures.gTex]
// format = "R8G8B8A8_UNORM"
// size = [8, 8]
// [samplers.sMinPoint]
// Filter = "MINIMUM_MIN_MAG_MIP_POINT"
// AddressU = "WRAP"
// AddressV = "MIRROR"
// [samplers.sMaxPoint]
// Filter = "MAXIMUM_MIN_MAG_MIP_POINT"
// AddressU = "CLAMP"
// AddressV = "WRAP"
// [samplers.sMinLinear]
// Filter = "MINIMUM_MIN_MAG_LINEAR_MIP_POINT"
// AddressU = "WRAP"
// AddressV = "BORDER"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.sMaxLinear]
// Filter = "MAXIMUM_MIN_MAG_LINEAR_MIP_POINT"
// AddressU = "MIRROR_ONCE"
// AddressV = "CLAMP"
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.0000003"
// source = "exact texels: a min/max of stored codes has no weights; float32 of c/255 (<= 2^-24 relative); coordinates >= 0.1 texel from where the footprint changes (gather = true), LODs away from the mip-selection ties"
Texture2D gTex : register(t0);
SamplerState sMinPoint : register(s0);
SamplerState sMaxPoint : register(s1);
SamplerState sMinLinear : register(s2);
SamplerState sMaxLinear : register(s3);

void Reduce(float2 uv, float lod, out float4 min_point, out float4 max_point,
            out float4 min_linear, out float4 max_linear)
{
    min_point = gTex.SampleLevel(sMinPoint, uv, lod);
    max_point = gTex.SampleLevel(sMaxPoint, uv, lod);
    min_linear = gTex.SampleLevel(sMinLinear, uv, lod);
    max_linear = gTex.SampleLevel(sMaxLinear, uv, lod);
}
