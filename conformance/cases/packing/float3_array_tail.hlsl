// description = """
// float3 a[2]: elements at 0 and 16; the scalar `b` packs at 28 in the tail of a[1]. glslang
// puts `b` at 32 (the array rounded up to 16-byte elements)."""
// kind = "cbuffer"
// tags = ["packing", "float3"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'b' at byte 32: it rounds the end of the array before it up to a register, as std140 does; FXC/DXC place it at 28, in that array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 32"
cbuffer Trap : register(b0)
{
    float3 a[2];
    float  b;
};
