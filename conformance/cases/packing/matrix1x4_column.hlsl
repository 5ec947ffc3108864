// description = """
// float1x4 column_major is four columns of one float, each in its own register (0, 16, 32,
// 48): 52 bytes; the float after it packs at 52."""
// kind = "cbuffer"
// tags = ["packing", "matrix1x4"]
// [xfail]
// glslang = "glslang types the HLSL float1x4 as a SPIR-V matrix of one column (OpTypeMatrix %v4float 1), which SPIR-V forbids ('Column Count ... must be at least 2', https://registry.khronos.org/SPIR-V/specs/unified1/SPIRV.html#OpTypeMatrix; spirv-val rejects it), and places 't' at 64 where FXC/DXC place it at 52; SPIRV-Cross turns the matrix into GLSL the driver rejects ('Trap[0].x.y')"
cbuffer Trap : register(b0)
{
    float1x4 m;
    float    t;
};
