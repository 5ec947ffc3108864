// description = """
// lit(n.l, n.h, m) = (1, n.l < 0 ? 0 : n.l, (n.l < 0 || n.h < 0) ? 0 : pow(n.h, m), 1) (HLSL
// reference): the specular term is 0 when either dot product is negative."""
// function = "L"
// tags = ["semantics", "lit", "intrinsic"]
// [inputs.nl]
// values = [0.5, -0.5, 0.5, 1.0]
// [inputs.nh]
// values = [0.5, 0.5, -0.5, 0.25]
// [inputs.m]
// values = [2.0, 2.0, 2.0, 0.5]
// [expect.values]
// return = [[1.0, 0.5, 0.25, 1.0], [1.0, 0.0, 0.0, 1.0], [1.0, 0.5, 0.0, 1.0], [1.0, 1.0, 0.5, 1.0]]
// [[compare]]
// rule = "ulp 5"
// source = "GLSL 4.30 s4.7.1: pow as exp2(m * log2 x), |t| <= 2: (3 + 2 * 2) ULP bound 7; the chosen powers of two are exact on llvmpipe, 5 kept"
// [xfail]
// glslang = "glslang's HLSL front end lowers lit() with n.h * m as the specular term instead of pow(n.h, m) (HLSL reference: https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-lit)"
float4 L(float nl, float nh, float m)
{
    return lit(nl, nh, m);
}
