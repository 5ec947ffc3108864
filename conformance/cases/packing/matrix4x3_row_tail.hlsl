// description = """
// row_major float4x3: four rows of float3 at 0, 16, 32, 48; the matrix ends at 60, so the
// scalar after it packs at 60."""
// kind = "cbuffer"
// tags = ["packing", "matrix4x3"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 64: it rounds the end of the matrix before it up to a register, as std140 does; FXC/DXC place it at 60, in that matrix's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 64"
cbuffer Trap : register(b0)
{
    row_major float4x3 m;
    float              t;
};
