// description = """
// fmod per DXC's lowering (d = x / y; (d >= -d ? frac(|d|) : -frac(|d|)) * y): for (-1e10,
// 7) the float32 quotient is an integer, so the result is 0, where C's exact fmod gives -1.
// Float % follows the same rule (docs/semantics.md)."""
// function = "F"
// tags = ["semantics", "fmod", "float"]
// [inputs.x]
// values = [-10000000000.0, 10000000000.0, 5.5]
// [inputs.y]
// values = [7.0, 7.0, 2.0]
// [expect.values]
// f = [0.0, 0.0, 1.5]
// m = [0.0, 0.0, 1.5]
void F(float x, float y, out float f, out float m)
{
    f = fmod(x, y);
    m = x % y;
}
