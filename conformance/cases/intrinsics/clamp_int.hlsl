// description = "clamp on ints: min(max(x, lo), hi) with lo <= hi and edge values of x."
// function = "F"
// tags = ["intrinsic", "clamp", "int"]
// lanes = 68
// [inputs.x]
// gen = "int_edges"
// [inputs.lo]
// gen = "uniform"
// range = [-40, 0]
// [inputs.hi]
// gen = "uniform"
// range = [0, 40]
// [expect]
// oracle = "intrinsics_oracles.py:clamp"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(int x, int lo, int hi)
{
    return clamp(x, lo, hi);
}
