// description = """
// sign returns int: -1, 0 or 1; sign(-0) = 0 and sign(NaN) = 0 (the intrinsic table's D3D
// rule)."""
// function = "F"
// tags = ["intrinsic", "sign", "nan", "special"]
// lanes = 16
// [inputs.x]
// gen = "special"
// [expect]
// oracle = "intrinsics_oracles.py:sign"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
int F(float x)
{
    return sign(x);
}
