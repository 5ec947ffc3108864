// description = """
// Luna's cbPass (six float4x4, eye position + pad, render target sizes, times, ambient, Light
// gLights[16]): gLights at 448 with stride 48, 1216 bytes in all. The whole reference
// Default.hlsl layout is read back."""
// kind = "cbuffer"
// tags = ["packing", "luna"]
// source = "../../../reference/Default.hlsl"
// cbuffer = "cbPass"
