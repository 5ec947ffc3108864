// description = """
// int4 a[2] fills two whole registers; the int after it starts at 32 (no tail left)."""
// kind = "cbuffer"
// tags = ["packing", "int4"]
cbuffer Trap : register(b0)
{
    int4 a[2];
    int  b;
};
