// description = """
// trunc on the float32 edge values: round toward zero: trunc(-1.5) = -1, trunc(+-inf) = +-inf.
// Exact."""
// function = "F"
// tags = ["intrinsic", "trunc", "special"]
// dtypes = ["float16", "float32", "float64"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "numpy:trunc"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return trunc(x);
}
