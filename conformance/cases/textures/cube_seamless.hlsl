// description = "SampleLevel on a TextureCube (R32_FLOAT, 8x8 faces): face selection, and bilinear taps spilling to the adjacent face (D3D11.3 7.18.12; GL_TEXTURE_CUBE_MAP_SEAMLESS)"
// function = "F"
// tags = ["textures"]
// lanes = 512
// executors = ["numpy", "gl", "glslang"]
// [inputs.dir]
// gen = "cubedir"
// size = 8
// [inputs.lod]
// gen = "lod"
// range = [-2.0, 4.0]
// [textures.gTex]
// format = "R32_FLOAT"
// size = [8, 8]
// [samplers.s0]
// Filter = "MIN_MAG_MIP_LINEAR"
// AddressU = "CLAMP"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [samplers.s1]
// Filter = "MIN_MAG_MIP_POINT"
// AddressU = "CLAMP"
// AddressV = "CLAMP"
// AddressW = "CLAMP"
// BorderColor = [0.25, 0.5, 0.75, 1.0]
// [expect]
// agree = true
// reference = "numpy-float64"
// [[compare]]
// rule = "abs 0.00586"
// source = "2 linear axes + a mip blend: 3 x 2^-9 (D3D11.3 7.18.16.1; float32 texels)"
TextureCube gTex : register(t0);
SamplerState s0 : register(s0);
SamplerState s1 : register(s1);

void F(float3 dir, float lod, out float4 tri, out float4 pt)
{
    tri = gTex.SampleLevel(s0, dir, lod);
    pt = gTex.SampleLevel(s1, dir, lod);
}
