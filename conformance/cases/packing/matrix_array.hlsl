// description = """
// An array of float2x2 (column_major): every element starts a register; each element is two
// columns (16 + 8 = 24 bytes), stride 32; the scalar after the array packs at 32 + 24 = 56."""
// kind = "cbuffer"
// tags = ["packing", "matrix"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 64: it rounds the end of the matrix array before it up to a register, as std140 does; FXC/DXC place it at 56, in that matrix array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 64"
cbuffer Trap : register(b0)
{
    float2x2 m[2];
    float    t;
};
