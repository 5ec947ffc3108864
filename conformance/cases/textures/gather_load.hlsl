// description = "Gather (red; the order (u0,v1), (u1,v1), (u1,v0), (u0,v0) of 22.4.2) with every address mode, and Load of in-range texels at every mip (22.4.6)"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.uv]
// gen = "texel"
// size = 8
// range = [-2.0, 3.0]
// gather = true
// [inputs.xy]
// gen = "uniform"
// range = [0, 7]
// [inputs.mip]
// gen = "uniform"
// range = [0, 3]
// [textures.gTex]
// format = "R8G8B8A8_UNORM"
// size = [8, 8]
// [samplers.s0]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "WRAP"
// AddressV = "WRAP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s1]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "MIRROR"
// AddressV = "MIRROR"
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
// AddressV = "BORDER"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s4]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "MIRROR_ONCE"
// AddressV = "MIRROR_ONCE"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.0000003"
// source = "exact texels: both read the same stored codes; float32 of c/255 (<= 2^-24 relative)"
Texture2D gTex : register(t0);
SamplerState s0 : register(s0);
SamplerState s1 : register(s1);
SamplerState s2 : register(s2);
SamplerState s3 : register(s3);
SamplerState s4 : register(s4);

void F(float2 uv, int2 xy, int mip, out float4 g0, out float4 g1, out float4 g2, out float4 g3,
       out float4 g4, out float4 texel)
{
    g0 = gTex.Gather(s0, uv);
    g1 = gTex.Gather(s1, uv);
    g2 = gTex.Gather(s2, uv);
    g3 = gTex.Gather(s3, uv);
    g4 = gTex.Gather(s4, uv);
    texel = gTex.Load(int3(xy >> mip, mip));
}
