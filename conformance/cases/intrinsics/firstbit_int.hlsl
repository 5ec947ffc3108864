// description = """
// firstbithigh of an int counts from the sign side: the highest bit that differs from the
// sign bit (D3D11 firstbit_shi), so 0 and -1 both give -1, -2 gives 0 and -257 (~256) gives 8;
// firstbitlow of an int is the lowest set bit of its two's complement (-1 for 0)."""
// function = "F"
// tags = ["intrinsic", "firstbithigh", "firstbitlow", "bits", "signed"]
// [inputs.v]
// values = [0, 1, -1, -2, 2147483647, -2147483648, 256, -257]
// [expect.values]
// high = [-1, 0, -1, 0, 30, 30, 8, 8]
// low = [-1, 0, 0, 1, 0, 31, 8, 0]
void F(int v, out int high, out int low)
{
    high = firstbithigh(v);
    low = firstbitlow(v);
}
