// description = "dot of int3s wraps modulo 2^32."
// function = "F"
// tags = ["intrinsic", "dot", "int"]
// lanes = 64
// [inputs.a]
// gen = "int_edges"
// [inputs.b]
// gen = "uniform"
// range = [-3, 3]
// [expect]
// oracle = "intrinsics_oracles.py:dot"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(int3 a, int3 b)
{
    return dot(a, b);
}
