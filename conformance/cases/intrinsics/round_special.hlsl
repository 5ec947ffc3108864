// description = "round on the float32 edge values: round to nearest, ties to even (D3D11.3 round_ne). Exact."
// function = "F"
// tags = ["intrinsic", "round", "special"]
// dtypes = ["float16", "float32", "float64"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:round_even"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return round(x);
}
