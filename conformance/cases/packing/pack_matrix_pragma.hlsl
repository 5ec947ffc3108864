// description = """
// #pragma pack_matrix(row_major) makes matrices declared after it row_major: `r` is rows in
// registers, while `c` (explicitly column_major) stays columns."""
// kind = "cbuffer"
// tags = ["packing", "pack"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 112: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 108, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 112"
#pragma pack_matrix(row_major)

cbuffer Trap : register(b0)
{
    float3x4               r;
    column_major float3x4  c;
    float                  t;
};
