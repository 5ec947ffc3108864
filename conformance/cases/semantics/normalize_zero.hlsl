// description = """
// normalize of the zero vector is NaN in every component (v * rsqrt(0) = 0 * inf), as DXC
// lowers it; no guard is added unless --stable asks for one."""
// function = "N"
// tags = ["semantics", "normalize", "intrinsic", "zero"]
// [inputs.v]
// values = [[0.0, 0.0, 0.0], [-0.0, 0.0, -0.0], [3.0, 0.0, 4.0]]
// [expect.values]
// return = [[nan, nan, nan], [nan, nan, nan], [0.6, 0.0, 0.8]]
// [[compare]]
// rule = "ulp 4"
// source = "GLSL 4.30 s4.7.1: inversesqrt is 2 ULP, the dot product and the scaling correctly rounded: 4 ULP for the finite lane"
float3 N(float3 v)
{
    return normalize(v);
}
