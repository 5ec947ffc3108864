// description = """
// min(a, b) over every pair of float32 edge values: the smaller operand; a NaN operand loses
// (D3D10 min); min/max of +0 and -0 may be either zero."""
// function = "F"
// tags = ["intrinsic", "min", "nan", "special"]
// dtypes = ["float16", "float32", "float64"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "special"
// [inputs.b]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:hmin"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float a, float b)
{
    return min(a, b);
}
