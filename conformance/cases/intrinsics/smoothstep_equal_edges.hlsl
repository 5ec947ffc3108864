// description = """
// smoothstep(a, a, x): D3D's definition divides by 0: x > a gives +inf -> 1, x < a gives -inf
// -> 0, x == a gives NaN -> saturate -> 0 (GLSL's built-in is undefined for edge0 >= edge1)."""
// function = "F"
// tags = ["intrinsic", "smoothstep", "edge"]
// [inputs.a]
// values = [0.5, 0.5, 0.5, -1.0, -1.0, 0.0, 0.0]
// [inputs.x]
// values = [0.75, 0.25, 0.5, 0.0, -2.0, 0.001, -0.0]
// [expect.values]
// return = [1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0]
// [[compare]]
// rule = "exact"
// source = "the D3D formula by hand: saturate of +-inf or NaN"
// [xfail]
// glslang = "glslang emits GLSL smoothstep(), undefined for edge0 >= edge1 (GLSL 4.30 s8.3); llvmpipe returns 0"
// gl = "llvmpipe evaluates D3D's (x - a) / (a - a) to 0 instead of +-inf or NaN (observed; GLSL 4.30 s4.7.1 bounds a / b only for |b| in [2^-126, 2^126]), so saturate gives 0 where D3D gives 1; the GL backend emits D3D's formula"
float F(float a, float x)
{
    return smoothstep(a, a, x);
}
