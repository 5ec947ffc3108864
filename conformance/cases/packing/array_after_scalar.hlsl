// description = """
// An array starts a new register even when the current one has room: `a` at 16 after the
// scalar `x` at 0."""
// kind = "cbuffer"
// tags = ["packing", "array"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'y' at byte 48: it rounds the end of the array before it up to a register, as std140 does; FXC/DXC place it at 36, in that array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 48"
cbuffer Trap : register(b0)
{
    float x;
    float a[2];
    float y;
};
