// description = "min on int edge values (signed comparison)."
// function = "F"
// tags = ["intrinsic", "min", "int"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "int_edges"
// [inputs.b]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:hmin"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(int a, int b)
{
    return min(a, b);
}
