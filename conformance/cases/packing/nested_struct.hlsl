// description = """
// A struct inside a struct starts a register inside its parent (inner at 16 of the outer
// struct), and the outer struct's tail is reused by `z`."""
// kind = "cbuffer"
// tags = ["packing", "nested"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'o.b' at byte 32: it rounds the end of the struct before it up to a register, as std140 does; FXC/DXC place it at 28, in that struct's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules), and 'z' at 48 instead of 32 after the outer struct; the witness reads the bytes at 32"
struct Inner
{
    float3 p;
};

struct Outer
{
    float  a;
    Inner  inner;
    float  b;
};

cbuffer Trap : register(b0)
{
    Outer o;
    float z;
};
