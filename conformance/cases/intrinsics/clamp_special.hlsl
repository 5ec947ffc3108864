// description = """
// clamp(x, 0, 1) = min(max(x, 0), 1) with D3D's NaN rules: clamp(NaN, 0, 1) = 0; +-inf clamp
// to the bounds."""
// function = "F"
// tags = ["intrinsic", "clamp", "nan"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:clamp01"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return clamp(x, 0.0f, 1.0f);
}
