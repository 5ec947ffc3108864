// description = "--fast=rsqrt: normalize(v) as v * rsqrt(dot(v, v)), against the float64 oracle of normalize"
// function = "F"
// tags = ["fast", "rsqrt"]
// dtypes = ["float32", "float64"]
// executors = ["numpy", "gl"]
// fast = ["rsqrt"]
// [inputs.v]
// gen = "loguniform"
// range = [0.001, 1000.0]
// [expect]
// oracle = "hlslc.reference.oracles:normalize"
// [[compare]]
// executor = "numpy"
// rule = "ulp 5"
// source = "derived (hlslc/passes/fast.py): dot of 3 positive terms 3u relative, halved by the root: 1.5u; sqrt, the division 1/s and the product 0.5 ULP each; u <= 1 ULP relative: 4.5 ULP"
// [[compare]]
// executor = "gl"
// rule = "ulp 7"
// source = "GLSL 4.30 s4.7.1: dot inherited (3u, halved: 1.5u), inversesqrt 2 ULP (4u relative), the product 0.5 ULP: 6.5 ULP"

float3 F(float3 v)
{
    return normalize(v);
}
