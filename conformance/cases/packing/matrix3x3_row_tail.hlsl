// description = """
// row_major float3x3: three rows at 0, 16, 32, size 44; the scalar after it packs at 44."""
// kind = "cbuffer"
// tags = ["packing", "matrix3x3"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 's' at byte 48: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 44, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 48"
cbuffer Trap : register(b0)
{
    row_major float3x3 m;
    float              s;
};
