// description = """
// C precedence, which HLSL follows: == binds tighter than &, so a & b == c is a & (b == c);
// shifts bind tighter than comparisons."""
// function = "P"
// tags = ["semantics", "precedence"]
// [inputs.a]
// values = [5, 6, 7]
// [inputs.b]
// values = [3, 2, 3]
// [inputs.c]
// values = [3, 3, 3]
// [expect.values]
// r = [1, 0, 1]
// s = [1, 1, 1]
void P(int a, int b, int c, out int r, out int s)
{
    r = a & b == c;
    s = 1 << 2 < 5;
}
