// description = "all/any of an int3 with zeros and edge values."
// function = "F"
// tags = ["intrinsic", "all", "any", "int"]
// lanes = 128
// [inputs.v]
// gen = "choice"
// from = [0, 0, 1, -1, -2147483648]
// [expect]
// oracle = "intrinsics_oracles.py:all_any"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
void F(int3 v, out bool all_, out bool any_)
{
    all_ = all(v);
    any_ = any(v);
}
