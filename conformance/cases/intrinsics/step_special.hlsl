// description = "step(y, x) = x >= y ? 1 : 0 over every pair of edge values; a NaN operand gives 0."
// function = "F"
// tags = ["intrinsic", "step", "nan", "special"]
// cross = ["y", "x"]
// [inputs.y]
// gen = "special"
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:step"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float y, float x)
{
    return step(y, x);
}
