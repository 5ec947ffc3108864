// description = "sign on int edge values."
// function = "F"
// tags = ["intrinsic", "sign", "int"]
// lanes = 17
// [inputs.x]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:sign"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(int x)
{
    return sign(x);
}
