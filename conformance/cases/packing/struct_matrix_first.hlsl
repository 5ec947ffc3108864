// description = """
// A struct opening with a float4x4 (column_major: 64 bytes) then a float2 at 64 and a float at
// 72; the struct is 76 bytes and the cbuffer's next float packs at 76."""
// kind = "cbuffer"
// tags = ["packing", "struct"]
// [xfail]
// glslang = "glslang's HLSL front end (--hlsl-offsets) places 'after' at byte 80: it rounds the end of the struct before it up to a register, as std140 does; FXC/DXC place it at 76, in that struct's unused tail (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-packing-rules); the witness reads the bytes at 80"
struct S
{
    float4x4 m;
    float2   uv;
    float    w;
};

cbuffer Trap : register(b0)
{
    S     s;
    float after;
};
