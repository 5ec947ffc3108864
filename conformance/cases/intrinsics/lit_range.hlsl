// description = """
// lit(n.l, n.h, m) = (1, n.l < 0 ? 0 : n.l, n.l < 0 || n.h < 0 ? 0 : pow(n.h, m), 1), with
// negative n.l and n.h in the domain."""
// function = "F"
// tags = ["intrinsic", "lit"]
// [inputs.nl]
// gen = "uniform"
// range = [-0.5, 1.0]
// [inputs.nh]
// gen = "uniform"
// range = [-0.25, 1.0]
// [inputs.m]
// gen = "uniform"
// range = [1.0, 16.0]
// [expect]
// oracle = "intrinsics_oracles.py:lit"
// [[compare]]
// rule = "ulp 80 or abs 1e-30"
// source = "GLSL 4.30 s4.7.1: pow as exp2(m log2 n.h), |m log2 n.h| <= 16 for n.h >= 0.5: (3 + 32) + 16 ln2 3 + ...; below n.h = 0.5 the exponent grows, so tiny results get the abs term"
// [xfail]
// glslang = "glslang's HLSL lit() computes the specular term as n.h * m instead of pow(n.h, m) (https://learn.microsoft.com/windows/win32/direct3dhlsl/dx-graphics-hlsl-lit)"
float4 F(float nl, float nh, float m)
{
    return lit(nl, nh, m);
}
