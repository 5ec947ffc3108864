// description = """
// D3D ftoi saturates: values beyond the int range give INT_MAX / INT_MIN, NaN gives 0
// (D3D11.3 functional spec 3.2.3.1, 'Float -> Integer conversion'; DXIL fptosi is lowered
// with the same rule by the D3D runtime)."""
// function = "ToInt"
// tags = ["semantics", "conversion", "saturate"]
// [inputs.x]
// values = [3000000000.0, -3000000000.0, nan, inf, -inf, 2147483520.0, -2147483648.0]
// [expect.values]
// return = [2147483647, -2147483648, 0, 2147483647, -2147483648, 2147483520, -2147483648]
// [xfail]
// glslang = "spirv-cross writes OpConvertFToS as GLSL int(), which GLSL 4.30 s5.4.1 leaves undefined for values outside the int range (llvmpipe wraps); D3D saturates"
int ToInt(float x)
{
    return (int)x;
}
