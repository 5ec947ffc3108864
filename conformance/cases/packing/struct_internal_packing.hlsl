// description = """
// Inside a struct the same rules hold: float then float3 share a register (b at 4), float2 c
// moves to 16, float d packs at 24."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'e' at byte 48: it rounds the end of the struct before it up to a register, as std140 does; FXC/DXC place it at 32, in that struct's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 48"
struct S
{
    float  a;
    float3 b;
    float2 c;
    float  d;
};

cbuffer Trap : register(b0)
{
    S s;
    float2 e;
};
