// description = """
// The classic DXC issue 1202 layout: float3 at 0, int b[3] at 16/32/48, float3 c at 52 in the
// tail of b[2] (std140 and glslang: 64)."""
// kind = "cbuffer"
// tags = ["packing", "int"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'c' at byte 64: it rounds the end of the array before it up to a register, as std140 does; FXC/DXC place it at 52, in that array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 64"
cbuffer Trap : register(b0)
{
    float3 a;
    int    b[3];
    float3 c;
};
