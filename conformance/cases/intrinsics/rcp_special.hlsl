// description = """
// rcp at the edges: rcp(+-0) = +-inf, rcp(+-inf) = +-0, rcp(NaN) = NaN, rcp(max) is a denormal
// (or 0 when flushed)."""
// function = "F"
// tags = ["intrinsic", "rcp", "special"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:rcp"
// [[compare]]
// rule = "ulp 3"
// source = "GLSL 4.30 s4.7.1: 2.5 ULP on the finite lanes"
float F(float x)
{
    return rcp(x);
}
