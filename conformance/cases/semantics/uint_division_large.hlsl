// description = """
// uint division and remainder above 2^31 (no sign): 4294967295 / 16 = 268435455 r 15,
// 2147483648 / 3 = 715827882 r 2."""
// function = "DivMod"
// tags = ["semantics", "uint", "division"]
// [inputs.a]
// values = [4294967295, 2147483648, 100]
// [inputs.b]
// values = [16, 3, 7]
// [expect.values]
// q = [268435455, 715827882, 14]
// r = [15, 2, 2]
void DivMod(uint a, uint b, out uint q, out uint r)
{
    q = a / b;
    r = a % b;
}
