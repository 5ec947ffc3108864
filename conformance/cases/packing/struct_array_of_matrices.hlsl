// description = """
// A struct holding a row_major float3x3 and a float: the matrix starts at the struct's start
// (3 rows, 44 bytes), the float packs at 44 in the matrix's tail."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 's[0].w' at byte 64: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 60, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules), and so gives the struct array a stride of 64 instead of 48 (s[1] at 80, not 64); the witness reads the bytes at 64"
struct S
{
    row_major float3x3 m;
    float              w;
};

cbuffer Trap : register(b0)
{
    float x;
    S     s[2];
};
