// description = "min on uint edge values (unsigned comparison: 0x80000000 > 1)."
// function = "F"
// tags = ["intrinsic", "min", "uint"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "int_edges"
// [inputs.b]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:hmin"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
uint F(uint a, uint b)
{
    return min(a, b);
}
