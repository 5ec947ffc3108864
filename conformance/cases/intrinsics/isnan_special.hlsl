// description = """
// isnan on the edge values of float32 (subnormals are finite and not NaN; so is the largest
// float)."""
// function = "F"
// tags = ["intrinsic", "isnan", "nan", "special"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:isnan"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
bool F(float x)
{
    return isnan(x);
}
