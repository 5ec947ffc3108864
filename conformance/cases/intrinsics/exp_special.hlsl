// description = """
// exp and exp2 at the edges: exp(-inf) = 0, exp(inf) = inf, exp(NaN) = NaN, exp(0) = 1,
// exp(88.8) overflows to inf."""
// function = "F"
// tags = ["intrinsic", "exp", "exp2", "special"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -1.0, inf, -inf, nan, 88.8, 128.5, -104.0, -150.0, 0.5]
// [expect]
// oracle = "intrinsics_oracles.py:exp_pair"
// [[compare]]
// rule = "ulp 300"
// source = "GLSL 4.30 s4.7.1: exp/exp2 (3 + 2|x|) ULP, |x| <= 150 (the finite lanes)"
void F(float x, out float e, out float e2)
{
    e = exp(x);
    e2 = exp2(x);
}
