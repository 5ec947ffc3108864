// description = "saturate over [-2, 3] and float16: a clamp, exact in every dtype."
// function = "F"
// tags = ["intrinsic", "saturate"]
// dtypes = ["float16", "float32", "float64"]
// [inputs.x]
// gen = "uniform"
// range = [-2.0, 3.0]
// [expect]
// oracle = "intrinsics_oracles.py:saturate"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return saturate(x);
}
