// description = """
// abs on the float32 edge values: abs clears the sign: abs(-0) = +0, abs(-inf) = inf, NaN
// stays NaN. Exact."""
// function = "F"
// tags = ["intrinsic", "abs", "special"]
// dtypes = ["float16", "float32", "float64"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:abs_"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return abs(x);
}
