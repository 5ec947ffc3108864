// description = """
// uint >> is a logical shift (zeros enter from the left), int >> arithmetic: 0x80000000u >>
// 31 = 1; shift amounts are masked to 5 bits (>> 32 is >> 0)."""
// function = "Shift"
// tags = ["semantics", "uint", "shift"]
// [inputs.a]
// values = [4294967295, 2147483648, 1, 4294967288]
// [inputs.b]
// values = [1, 31, 32, 35]
// [expect.values]
// l = [4294967294, 0, 1, 4294967232]
// r = [2147483647, 1, 1, 536870911]
void Shift(uint a, uint b, out uint l, out uint r)
{
    l = a << b;
    r = a >> b;
}
