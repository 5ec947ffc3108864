// description = """
// D3D ftou: negative values and NaN give 0, values beyond 2^32 - 1 give 0xFFFFFFFF, others
// truncate (D3D11.3 functional spec 3.2.3.1)."""
// function = "ToUint"
// tags = ["semantics", "conversion", "saturate"]
// [inputs.x]
// values = [-1.5, 5000000000.0, nan, 4294967040.0, 0.99, inf, -inf]
// [expect.values]
// return = [0, 4294967295, 0, 4294967040, 0, 4294967295, 0]
// [xfail]
// glslang = "spirv-cross writes OpConvertFToU as GLSL uint(), undefined in GLSL 4.30 s5.4.1 for negative or out-of-range values; D3D saturates"
uint ToUint(float x)
{
    return (uint)x;
}
