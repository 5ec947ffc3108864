// description = "max on uint edge values (unsigned comparison: 0x80000000 > 1)."
// function = "F"
// tags = ["intrinsic", "max", "uint"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "int_edges"
// [inputs.b]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:hmax"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
uint F(uint a, uint b)
{
    return max(a, b);
}
