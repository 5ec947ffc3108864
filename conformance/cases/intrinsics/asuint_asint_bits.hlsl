// description = """
// asuint and asint reinterpret a float's 32 bits (IEEE binary32) without conversion; asfloat
// of the result gives the float back.  Expected bits from the IEEE 754 encodings (1.0 =
// 0x3F800000, -2.5 = 0xC0200000, -0.0 = 0x80000000, 0.1f = 0x3DCCCCCD)."""
// function = "Bits"
// tags = ["intrinsic", "asuint", "asint", "asfloat", "bits"]
// [inputs.x]
// values = [1.0, -2.5, 0.0, -0.0, 0.1, 3.0e38]
// [expect.values]
// u = [1065353216, 3223322624, 0, 2147483648, 1036831949, 2137108966]
// i = [1065353216, -1071644672, 0, -2147483648, 1036831949, 2137108966]
// back = [1.0, -2.5, 0.0, -0.0, 0.1, 3.0e38]
void Bits(float x, out uint u, out int i, out float back)
{
    u = asuint(x);
    i = asint(x);
    back = asfloat(u) + asfloat(asint(x)) * 0.0 + asfloat(asuint(i)) * 0.0;
}
