// description = """
// max(a, b) over every pair of float32 edge values: the larger operand; a NaN operand loses
// (D3D10 max); min/max of +0 and -0 may be either zero."""
// function = "F"
// tags = ["intrinsic", "max", "nan", "special"]
// dtypes = ["float16", "float32", "float64"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "special"
// [inputs.b]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:hmax"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float a, float b)
{
    return max(a, b);
}
