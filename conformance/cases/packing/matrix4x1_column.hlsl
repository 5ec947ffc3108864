// description = """
// float4x1 column_major is a single column of four floats: one register; the float after it
// starts at 16."""
// kind = "cbuffer"
// tags = ["packing", "matrix4x1"]
// [xfail]
// glslang = "spirv-cross writes the HLSL 4x1/1x4 matrix as GLSL 'mat4x1'/'mat1x4', which GLSL 4.30 s4.1.6 does not have (matrices are 2..4 by 2..4); the driver rejects it"
cbuffer Trap : register(b0)
{
    float4x1 m;
    float    t;
};
