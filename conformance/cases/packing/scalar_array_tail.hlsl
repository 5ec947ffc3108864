// description = """
// Every element of an array starts a register (float a[3] at 0, 16, 32), but nothing pads the
// end of the array: `b` packs into the last element's register at 36."""
// kind = "cbuffer"
// tags = ["packing", "scalar"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'b' at byte 48: it rounds the end of the array before it up to a register, as std140 does; FXC/DXC place it at 36, in that array's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 48"
cbuffer Trap : register(b0)
{
    float a[3];
    float b;
};
