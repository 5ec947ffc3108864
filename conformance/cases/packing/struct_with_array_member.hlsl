// description = """
// A struct holding an array: the array starts a register inside the struct, each element in
// its own register, and the struct ends right after the last element (28 bytes here), so
// `after` packs at 16 + 28 = 44."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'after' at byte 64: it rounds the end of the struct before it up to a register, as std140 does; FXC/DXC place it at 60, in that struct's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 64"
struct S
{
    float  k;
    float3 v[2];
};

cbuffer Trap : register(b0)
{
    float x;
    S     s;
    float after;
};
