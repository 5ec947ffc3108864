// description = """
// floor on the float32 edge values: round toward -inf: floor(-0.5) = -1, floor(+-inf) = +-inf.
// Exact."""
// function = "F"
// tags = ["intrinsic", "floor", "special"]
// dtypes = ["float16", "float32", "float64"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "numpy:floor"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return floor(x);
}
