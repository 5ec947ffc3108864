// description = "all/any of a float4: a component counts when it is non-zero, so NaN counts and -0 does not."
// function = "F"
// tags = ["intrinsic", "all", "any"]
// lanes = 256
// [inputs.v]
// gen = "choice"
// from = [0.0, -0.0, 1.0, nan, inf, 1e-45]
// [expect]
// oracle = "intrinsics_oracles.py:all_any"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
void F(float4 v, out bool all_, out bool any_)
{
    all_ = all(v);
    any_ = any(v);
}
