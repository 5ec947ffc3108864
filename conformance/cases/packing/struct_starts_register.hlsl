// description = """
// A struct member starts a register: S at 16 after the scalar at 0, although S's first field
// would fit at 4."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'y' at byte 32: it rounds the end of the struct before it up to a register, as std140 does; FXC/DXC place it at 28, in that struct's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 32"
struct S
{
    float f;
    float2 g;
};

cbuffer Trap : register(b0)
{
    float x;
    S     s;
    float y;
};
