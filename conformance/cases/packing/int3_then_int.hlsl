// description = """
// int3 at 0, int at 12 (shares the register), int2 at 16, int2 at 24."""
// kind = "cbuffer"
// tags = ["packing", "int3"]
cbuffer Trap : register(b0)
{
    int3 a;
    int  b;
    int2 c;
    int2 d;
};
