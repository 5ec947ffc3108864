// description = "saturate on special values: NaN gives 0 (D3D10 rule), +-inf clamp, -0 stays a zero"
// function = "F"
// tags = ["intrinsic", "saturate", "nan"]
// dtypes = ["float16", "float32", "float64"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:saturate"
// [[compare]]
// rule = "exact"
// source = "D3D10 functional spec 3.1: saturate is min(max(x, 0), 1) with NaN -> 0; no rounding"
// [[compare]]
// executor = "numpy-float32"
// rule = "exact or abs 1.1754944e-38"
// source = "D3D11 functional spec 3.1.3.3: float32 denormals may be flushed to a signed zero (our d3d fp mode flushes)"
float F(float x)
{
    return saturate(x);
}
