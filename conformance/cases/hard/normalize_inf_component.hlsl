// description = """
// normalize of a vector with an infinite component (a degenerate upload, a position at
// infinity): D3D's v * rsqrt(dot(v, v)) gives inf * 0 = NaN in that component; --stable gives
// the limit of v / |v| as those components grow, the direction of the infinite components
// alone: (inf, 0, 0) -> (1, 0, 0), (-inf, inf, 0) -> (-1, 1, 0) / sqrt(2)"""
// function = "F"
// tags = ["hard", "normalize"]
// dtypes = ["float32", "float64"]
// stable = true
// [inputs.v]
// values = [[inf, 0.0, 0.0], [-inf, inf, 0.0], [0.0, 2.0, -inf], [inf, 3e38, 1.0]]
// [expect]
// oracle = "hard_oracles.py:normalize_limit"
// args = ["v"]
// [[compare]]
// rule = "rel 2e-7 or abs 1e-30"
// source = "the limit is a unit vector with components 0, +-1 or +-1/sqrt(2): one rounding of rsqrt(2) (GLSL 4.30 s4.7.1: inversesqrt 2 ULP) -- 2 ULP of 2^-24 relative = 1.2e-7, margin to 2e-7"
// [not_run]
// glslang = "--stable is an IR pass of hlslc; the witness compiles the HLSL with glslang's own front end (its unguarded outcome is in docs/stability.md)"
float3 F(float3 v)
{
    return normalize(v);
}
