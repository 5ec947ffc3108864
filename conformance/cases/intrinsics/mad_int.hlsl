// description = "mad on ints wraps modulo 2^32 like a * b + c."
// function = "F"
// tags = ["intrinsic", "mad", "int"]
// cross = ["a", "b"]
// [inputs.a]
// gen = "int_edges"
// [inputs.b]
// gen = "int_edges"
// [inputs.c]
// gen = "choice"
// from = [0, 1, -1, 2147483647]
// [expect]
// oracle = "intrinsics_oracles.py:mad"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
// [xfail]
// glslang = "glslang evaluates HLSL mad() on ints in float (then converts back), so INT_MAX + 0 becomes 2^31 and saturates; HLSL defines int mad as imad (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-mad)"
int F(int a, int b, int c)
{
    return mad(a, b, c);
}
