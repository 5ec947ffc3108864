// description = """
// clamp with NaN among the bounds: every pair of edge values as (lo, hi) for x = 0.25:
// min(max(x, lo), hi), each step dropping a NaN operand."""
// function = "F"
// tags = ["intrinsic", "clamp", "nan"]
// cross = ["lo", "hi"]
// [inputs.lo]
// gen = "special"
// [inputs.hi]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:clamp_quarter"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float lo, float hi)
{
    return clamp(0.25f, lo, hi);
}
