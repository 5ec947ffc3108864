// description = """
// inout copies in and out; out starts undefined and is written by the callee; the copy-out
// happens after the call, so the caller sees the callee's final values."""
// function = "Caller"
// tags = ["semantics", "out", "inout"]
// [inputs.x]
// values = [1.0, -2.5, 0.0]
// [expect.values]
// a = [3.0, -4.0, 1.0]
// b = [3.0, -0.5, 2.0]
void Bump(inout float v, out float w)
{
    w = v + 1.0f;
    v = v * 2.0f + 1.0f;
}

void Caller(float x, out float a, out float b)
{
    float v = x;
    float w;
    Bump(v, w);
    a = v;
    b = w + 1.0f;
}
