// description = """
// float2x3 (2 rows, 3 columns), column_major: three columns of float2 at 0, 16, 32: 40 bytes;
// the float2 after it packs at 40."""
// kind = "cbuffer"
// tags = ["packing", "matrix2x3"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 48: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 40, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 48"
cbuffer Trap : register(b0)
{
    float2x3 m;
    float2   t;
};
