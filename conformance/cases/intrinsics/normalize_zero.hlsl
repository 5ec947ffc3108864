// description = """
// normalize of a zero vector: 0 * rsqrt(0) = 0 * inf = NaN in every component (D3D's
// definition; the intrinsic table's note)."""
// function = "F"
// tags = ["intrinsic", "normalize", "edge"]
// [inputs.v]
// values = [[0.0, 0.0, 0.0], [-0.0, 0.0, -0.0], [0.0, -0.0, 0.0]]
// [expect]
// oracle = "intrinsics_oracles.py:normalize"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float3 F(float3 v)
{
    return normalize(v);
}
