// description = """
// Unary operators applied twice: -(-a), ~(~a), -(~a) and ~(-a) with a = 3 are (3, 3, 4, 2);
// the GLSL text must not fuse them into --a."""
// function = "Neg"
// tags = ["semantics", "unary"]
// [inputs.a]
// values = [3, -7, 0]
// [expect.values]
// return = [[3, 3, 4, 2], [-7, -7, -6, -8], [0, 0, 1, -1]]
int4 Neg(int a)
{
    return int4(-(-a), ~(~a), -(~a), ~(-a));
}
