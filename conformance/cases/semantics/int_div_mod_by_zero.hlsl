// description = """
// int x / 0 and x % 0: DXIL sdiv/srem leave them undefined; hlslc defines both as -1 (all
// bits set, as udiv does; docs/semantics.md). INT_MIN / -1 wraps to INT_MIN and INT_MIN % -1
// is 0."""
// function = "DivMod"
// tags = ["semantics", "int", "division", "zero"]
// [inputs.a]
// values = [7, -7, 0, -2147483648, -2147483648]
// [inputs.b]
// values = [0, 0, 0, -1, 0]
// [expect.values]
// q = [-1, -1, -1, -2147483648, -1]
// r = [-1, -1, -1, 0, -1]
// [xfail]
// glslang = "spirv-cross writes GLSL / and %, whose results GLSL 4.30 s5.9 leaves undefined for a zero divisor (llvmpipe: 0) and for INT_MIN % -1; HLSL/DXIL leave them undefined too, hlslc defines -1 (docs/semantics.md)"
void DivMod(int a, int b, out int q, out int r)
{
    q = a / b;
    r = a % b;
}
