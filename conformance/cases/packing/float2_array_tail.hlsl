// description = """
// float2 b[2]: elements at 0 and 16; the float2 `c` after it packs at 24, in the tail of the
// last element."""
// kind = "cbuffer"
// tags = ["packing", "float2"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'c' at byte 32: it rounds the end of the array before it up to a register, as std140 does; FXC/DXC place it at 24, in that array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules), and 'd' at 40 instead of 32; the witness reads the bytes at 32"
cbuffer Trap : register(b0)
{
    float2 b[2];
    float2 c;
    float  d;
};
