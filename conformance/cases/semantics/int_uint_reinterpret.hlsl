// description = """
// int <-> uint conversion keeps the bits: (uint)-1 = 4294967295, (uint)INT_MIN = 2147483648,
// and back."""
// function = "Bits"
// tags = ["semantics", "conversion"]
// [inputs.i]
// values = [-1, -2147483648, 5, 0]
// [expect.values]
// u = [4294967295, 2147483648, 5, 0]
// back = [-1, -2147483648, 5, 0]
void Bits(int i, out uint u, out int back)
{
    u = (uint)i;
    back = (int)u;
}
