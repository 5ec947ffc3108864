// description = """
// D3D min/max return the non-NaN operand (IEEE 754-2008 minNum/maxNum; D3D11.3 functional
// spec 3.1): max(NaN, 1) = 1, min(1, NaN) = 1, both NaN gives NaN; clamp(NaN, 0, 1) = 0 and
// saturate(NaN) = 0 follow."""
// function = "M"
// tags = ["semantics", "min", "max", "nan", "intrinsic"]
// [inputs.a]
// values = [nan, 1.0, nan, nan]
// [inputs.b]
// values = [1.0, nan, nan, 2.0]
// [expect.values]
// mx = [1.0, 1.0, nan, 2.0]
// mn = [1.0, 1.0, nan, 2.0]
// cl = [0.0, 1.0, 0.0, 0.0]
// sa = [0.0, 1.0, 0.0, 0.0]
void M(float a, float b, out float mx, out float mn, out float cl, out float sa)
{
    mx = max(a, b);
    mn = min(a, b);
    cl = clamp(a, 0.0f, 1.0f);
    sa = saturate(a);
}
