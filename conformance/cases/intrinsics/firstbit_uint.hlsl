// description = """
// firstbithigh / firstbitlow of uint: the index (from bit 0) of the highest / lowest set bit,
// 0xFFFFFFFF when no bit is set (HLSL reference, "firstbithigh", "firstbitlow"; D3D11 asm
// firstbit_hi / firstbit_lo return -1 for 0)."""
// function = "F"
// tags = ["intrinsic", "firstbithigh", "firstbitlow", "bits"]
// [inputs.v]
// values = [0, 1, 4294967295, 2147483648, 15790080, 12345678, 2147483647]
// [expect.values]
// high = [4294967295, 0, 31, 31, 23, 23, 30]
// low = [4294967295, 0, 0, 31, 12, 1, 0]
void F(uint v, out uint high, out uint low)
{
    high = firstbithigh(v);
    low = firstbitlow(v);
}
