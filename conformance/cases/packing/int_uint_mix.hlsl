// description = """
// int and uint pack like float: int a at 0, uint2 b at 4, int c at 12, uint3 d at 16, int e at
// 28."""
// kind = "cbuffer"
// tags = ["packing", "int"]
// [xfail]
// glslang = "glslang's offsets are D3D's here, but SPIRV-Cross can express the block neither flattened ('All basic types in a flattened block must be the same': int/uint/bool beside float) nor as a GL uniform block ('Buffer block cannot be expressed as any of std430, std140, scalar, even with enhanced layouts': std140 aligns the uint2 'b', at 4, to 8, OpenGL 4.3 core s7.6.2.2, https://registry.khronos.org/OpenGL/specs/gl/glspec43.core.pdf); the witness cannot read it"
cbuffer Trap : register(b0)
{
    int   a;
    uint2 b;
    int   c;
    uint3 d;
    int   e;
};
