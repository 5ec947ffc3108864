// description = """
// frexp(x, e): x = m * 2^e with |m| in [0.5, 1) (C's frexp; 0 gives 0, 0); ldexp(m, e) =
// m * 2^e gives x back exactly; modf(x, i): i = trunc(x) and the fraction x - i with the
// sign of x (C's modf).  Expected values from Python's math.frexp / math.modf in float64."""
// function = "F"
// tags = ["intrinsic", "frexp", "ldexp", "modf"]
// [inputs.x]
// values = [1.0, -2.5, 0.0, 0.375, 1000.0, -7.25, 1180591620717411303424.0, 9.5367431640625e-07]
// [expect.values]
// m = [0.5, -0.625, 0.0, 0.75, 0.9765625, -0.90625, 0.5, 0.5]
// e = [1.0, 2.0, 0.0, -1.0, 10.0, 3.0, 71.0, -19.0]
// back = [1.0, -2.5, 0.0, 0.375, 1000.0, -7.25, 1180591620717411303424.0, 9.5367431640625e-07]
// frac = [0.0, -0.5, 0.0, 0.375, 0.0, -0.25, 0.0, 9.5367431640625e-07]
// whole = [1.0, -2.0, 0.0, 0.0, 1000.0, -7.0, 1180591620717411303424.0, 0.0]
void F(float x, out float m, out float e, out float back, out float frac, out float whole)
{
    m = frexp(x, e);
    back = ldexp(m, e);
    frac = modf(x, whole);
}
