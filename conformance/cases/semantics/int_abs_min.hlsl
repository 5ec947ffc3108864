// description = """
// abs(INT_MIN) wraps to INT_MIN (two's complement has no +2^31); abs(-5) = 5."""
// function = "A"
// tags = ["semantics", "int", "abs"]
// [inputs.a]
// values = [-2147483648, -5, 7]
// [expect.values]
// return = [-2147483648, 5, 7]
int A(int a)
{
    return abs(a);
}
