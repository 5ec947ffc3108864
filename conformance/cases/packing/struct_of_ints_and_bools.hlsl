// description = """
// A struct of uint, bool2 and int: uint at 0, bool2 at 4, int at 12; the struct's 16 bytes end
// exactly at a register, the float3 after it starts at 16."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "SPIRV-Cross can express the block neither flattened ('All basic types in a flattened block must be the same': uint/bool/int beside float) nor as a GL uniform block ('Buffer block cannot be expressed as any of std430, std140, scalar, even with enhanced layouts': std140 aligns the bool2 'f.on', at 4, to 8, OpenGL 4.3 core s7.6.2.2, https://registry.khronos.org/OpenGL/specs/gl/glspec43.core.pdf); and glslang places 'v' at 32, rounding the struct up to its std140 size, where FXC/DXC place it at 16 (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules)"
struct Flags
{
    uint  mask;
    bool2 on;
    int   level;
};

cbuffer Trap : register(b0)
{
    Flags  f;
    float3 v;
};
