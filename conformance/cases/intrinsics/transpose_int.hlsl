// description = """
// transpose of an int3x2 (exact). GLSL has no integer matrices: our GL backend holds them as
// arrays of row vectors (passes/int_matrices.py, docs/glsl.md)."""
// function = "F"
// tags = ["intrinsic", "transpose", "matrix", "int"]
// lanes = 17
// [inputs.k]
// gen = "int_edges"
// [expect]
// oracle = "intrinsics_oracles.py:transpose"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
// [xfail]
// glslang = "spirv-cross writes the int3x2 as a GLSL type that does not exist (the driver rejects its output); GLSL 4.30 s4.1.6 has float and double matrices only"
int2x3 F(int3x2 k)
{
    return transpose(k);
}
