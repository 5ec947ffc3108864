// description = """
// IEEE signed zeros: -0 * 1 = -0, 0 - 0 = +0, -0 + -0 = -0 (compared bit for bit)."""
// function = "Z"
// tags = ["semantics", "float", "zero"]
// [inputs.x]
// values = [-0.0, 0.0]
// [expect.values]
// m = [-0.0, 0.0]
// d = [0.0, 0.0]
// s = [-0.0, 0.0]
// [[compare]]
// rule = "bits"
// source = "IEEE 754 section 6.3 (the sign of a zero sum or product)"
void Z(float x, out float m, out float d, out float s)
{
    m = x * 1.0f;
    d = x - x;
    s = x + x;
}
