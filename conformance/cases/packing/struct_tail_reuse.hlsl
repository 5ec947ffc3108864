// description = """
// Nothing pads the end of a struct: S is 16 + 12 = 28 bytes (float4, float3), so the scalar
// after it packs at 28 (FXC, DXC, Slang and proposal 0034 agree; std140 would use 32)."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 't' at byte 32: it rounds the end of the struct before it up to a register, as std140 does; FXC/DXC place it at 28, in that struct's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 32"
struct S
{
    float4 p;
    float3 q;
};

cbuffer Trap : register(b0)
{
    S     s;
    float t;
};
