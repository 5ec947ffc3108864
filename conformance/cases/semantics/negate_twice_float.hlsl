// description = """
// -(-(x + y)) is x + y; a driver rejects the GLSL text --(x + y)."""
// function = "Neg"
// tags = ["semantics", "unary"]
// [inputs.x]
// values = [1.5, -2.0]
// [inputs.y]
// values = [0.25, 0.5]
// [expect.values]
// return = [1.75, -1.5]
float Neg(float x, float y)
{
    return -(-(x + y));
}
