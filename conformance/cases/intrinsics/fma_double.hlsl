// description = """
// fma(a, b, c) = a * b + c for double (HLSL's fma is double-only).  Values where a * b is
// exact in double, so fused and unfused agree and the result is exact."""
// function = "F"
// tags = ["intrinsic", "fma", "double"]
// [inputs.a]
// values = [1.5, -2.0, 0.0, 3.0]
// [inputs.b]
// values = [2.0, 0.25, 7.0, -1.0]
// [expect.values]
// return = [4.0, 0.5, 1.0, -2.0]
double F(double a, double b)
{
    return fma(a, b, 1.0l);
}
