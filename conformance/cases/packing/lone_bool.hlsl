// description = """
// A cbuffer holding only a bool: 4 bytes at offset 0, read as a 32-bit value that is 0 or 1
// (D3D bool is 32 bits in a cbuffer)."""
// kind = "cbuffer"
// tags = ["packing", "lone"]
cbuffer Trap : register(b0)
{
    bool enabled;
};
