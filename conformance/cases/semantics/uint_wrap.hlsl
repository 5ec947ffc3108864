// description = """
// uint arithmetic wraps modulo 2^32: 0 - 1 = 4294967295, 0xFFFFFFFF + 1 = 0, 65536 * 65536 =
// 0."""
// function = "Wrap"
// tags = ["semantics", "uint", "wrap"]
// [inputs.a]
// values = [0, 4294967295, 65536, 3, 2147483648]
// [inputs.b]
// values = [1, 1, 65536, 4294967295, 2]
// [expect.values]
// s = [1, 0, 131072, 2, 2147483650]
// d = [4294967295, 4294967294, 0, 4, 2147483646]
// p = [0, 4294967295, 0, 4294967293, 0]
void Wrap(uint a, uint b, out uint s, out uint d, out uint p)
{
    s = a + b;
    d = a - b;
    p = a * b;
}
