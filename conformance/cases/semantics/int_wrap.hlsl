// description = """
// Signed int arithmetic wraps modulo 2^32 (two's complement; D3D integer ops have no
// overflow trap): INT_MAX + 1 = INT_MIN, INT_MIN - 1 = INT_MAX, 100000 * 100000 wraps."""
// function = "Wrap"
// tags = ["semantics", "int", "wrap"]
// [inputs.a]
// values = [2147483647, -2147483648, 100000, -7, 0]
// [inputs.b]
// values = [1, -1, 100000, 3, -1]
// [expect.values]
// s = [-2147483648, 2147483647, 200000, -4, -1]
// d = [2147483646, -2147483647, 0, -10, 1]
// p = [2147483647, -2147483648, 1410065408, -21, 0]
void Wrap(int a, int b, out int s, out int d, out int p)
{
    s = a + b;
    d = a - b;
    p = a * b;
}
