// description = """
// row_major float2x2: rows at 0 and 16 (8 bytes each), ending at 24: the float2 after it packs
// at 24."""
// kind = "cbuffer"
// tags = ["packing", "matrix2x2"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 32: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 24, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 32"
cbuffer Trap : register(b0)
{
    row_major float2x2 m;
    float2             t;
};
