// description = """
// countbits (population count) and reversebits (bit 0 <-> bit 31) of uint values, expected
// values counted by hand from the binary: 0x00F0F000 has 8 set bits and reverses to
// 0x000F0F00; 0x80000000 reverses to 1."""
// function = "F"
// tags = ["intrinsic", "countbits", "reversebits", "bits"]
// [inputs.v]
// values = [0, 1, 4294967295, 2147483648, 15790080, 12345678, 2147483647]
// [expect.values]
// count = [0, 1, 32, 1, 8, 12, 31]
// rev = [0, 2147483648, 4294967295, 1, 986880, 1921400064, 4294967294]
void F(uint v, out uint count, out uint rev)
{
    count = countbits(v);
    rev = reversebits(v);
}
