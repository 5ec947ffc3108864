// description = """
// Integer / and % truncate toward zero (C rules; HLSL follows them for int): -7 / 2 = -3 and
// -7 % 2 = -1, where NumPy's // and % floor (-4 and 1)."""
// function = "DivMod"
// tags = ["semantics", "int", "division"]
// [inputs.a]
// values = [7, -7, 7, -7, 0, 1, -1, 2147483647, -2147483647, 5]
// [inputs.b]
// values = [2, 2, -2, -2, 3, 3, 3, 2, 2, -5]
// [expect.values]
// q = [3, -3, -3, 3, 0, 0, 0, 1073741823, -1073741823, -1]
// r = [1, -1, 1, -1, 0, 1, -1, 1, -1, 0]
// [xfail]
// glslang = "spirv-cross writes OpSRem as GLSL %, whose result GLSL 4.30 s5.9 leaves undefined when an operand is negative (llvmpipe: 7 % -2 = 7); https://registry.khronos.org/OpenGL/specs/gl/GLSLangSpec.4.30.pdf"
void DivMod(int a, int b, out int q, out int r)
{
    q = a / b;
    r = a % b;
}
