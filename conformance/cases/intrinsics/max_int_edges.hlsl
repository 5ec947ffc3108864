// description = "max on int edge values (signed comparison)."
// function = "F"
// tags = ["intrinsic", "max", "int"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "int_edges"
// [inputs.b]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:hmax"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(int a, int b)
{
    return max(a, b);
}
