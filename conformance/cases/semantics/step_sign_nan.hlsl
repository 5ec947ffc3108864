// description = """
// step(y, x) = x >= y ? 1 : 0 is 0 when either is NaN (the comparison is false); sign(NaN) =
// 0 and sign(-0) = 0 (sign returns int)."""
// function = "S"
// tags = ["semantics", "step", "sign", "nan", "intrinsic"]
// [inputs.x]
// values = [nan, 1.0, -0.0, -3.0]
// [inputs.y]
// values = [1.0, nan, 0.0, -3.0]
// [expect.values]
// st = [0.0, 0.0, 1.0, 1.0]
// sg = [0, 1, 0, -1]
void S(float x, float y, out float st, out int sg)
{
    st = step(y, x);
    sg = sign(x);
}
