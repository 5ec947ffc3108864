// description = """
// row_major float3x2 (3 rows of float2) at 0, 16, 32: 40 bytes; the float after it at 40."""
// kind = "cbuffer"
// tags = ["packing", "matrix3x2"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 48: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 40, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 48"
cbuffer Trap : register(b0)
{
    row_major float3x2 m;
    float              t;
};
