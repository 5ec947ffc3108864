// description = """
// log of float32 denormals: the IEEE value, or -inf when the implementation flushes the input
// (both allowed)."""
// function = "F"
// tags = ["intrinsic", "log", "denormal"]
// lanes = 64
// [inputs.x]
// gen = "subnormal"
// [expect]
// oracle = "numpy:log"
// [[compare]]
// rule = "ulp 3 or abs 4.7684e-7"
// source = "GLSL 4.30 s4.7.1: log/log2 3 ULP outside [0.5, 2], absolute error < 2^-21 inside"
// [xfail]
// gl = "llvmpipe: log of a float32 denormal is about log(2^-127) (-88.03 for log), neither the IEEE value nor the flushed -inf that GLSL 4.30 s4.7.1 allows"
// glslang = "llvmpipe: log of a float32 denormal is about log(2^-127) (-88.03 for log), neither the IEEE value nor the flushed -inf that GLSL 4.30 s4.7.1 allows"
float F(float x)
{
    return log(x);
}
