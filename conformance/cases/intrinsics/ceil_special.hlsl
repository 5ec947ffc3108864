// description = """
// ceil on the float32 edge values: round toward +inf: ceil(-0.5) = -0, ceil(+-inf) = +-inf,
// NaN stays NaN. Exact."""
// function = "F"
// tags = ["intrinsic", "ceil", "special"]
// dtypes = ["float16", "float32", "float64"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "numpy:ceil"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return ceil(x);
}
