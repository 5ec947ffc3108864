// description = """
// bool takes 4 bytes in a cbuffer, like int: a bool after a float3 shares its register (at
// 12); bool3 after a bool moves to 16 (it does not fit in 4 bytes)."""
// kind = "cbuffer"
// tags = ["packing", "bool"]
// [xfail]
// glslang = "glslang's offsets are D3D's here, but SPIRV-Cross can express the block neither flattened ('All basic types in a flattened block must be the same': int/uint/bool beside float) nor as a GL uniform block ('Buffer block cannot be expressed as any of std430, std140, scalar, even with enhanced layouts': std140 aligns the bool3 'd', at 20, to 16, OpenGL 4.3 core s7.6.2.2, https://registry.khronos.org/OpenGL/specs/gl/glspec43.core.pdf); the witness cannot read it"
cbuffer Trap : register(b0)
{
    float3 a;
    bool   b;
    bool   c;
    bool3  d;
    bool2  e;
};
