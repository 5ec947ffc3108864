// description = """
// abs on int edge values: abs(INT_MIN) wraps to INT_MIN (two's complement), as DXIL's imax(x,
// -x)."""
// function = "F"
// tags = ["intrinsic", "abs", "int"]
// lanes = 17
// [inputs.x]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:abs_"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(int x)
{
    return abs(x);
}
