// description = """
// An array of a 24-byte struct (float3, float2) has a 32-byte stride: s[0] at 0, s[1] at 32,
// and the scalar after it at 56, in the tail of s[1]."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'c' at byte 64: it rounds the end of the struct array before it up to a register, as std140 does; FXC/DXC place it at 56, in that struct array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 64"
struct S
{
    float3 a;
    float2 b;
};

cbuffer Trap : register(b0)
{
    S     s[2];
    float c;
};
