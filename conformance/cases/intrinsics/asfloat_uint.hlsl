// description = """
// asfloat of a uint is the float with those 32 bits (IEEE binary32): 0x3F800000 = 1.0,
// 0xC0200000 = -2.5, 0x7F800000 = +inf, 0x3DCCCCCD = 0.1f, 0x7F7FFFFF = FLT_MAX."""
// function = "F"
// tags = ["intrinsic", "asfloat", "bits"]
// [inputs.u]
// values = [1065353216, 3223322624, 2139095040, 1036831949, 2139095039]
// [expect.values]
// return = [1.0, -2.5, inf, 0.10000000149011612, 3.4028234663852886e38]
float F(uint u)
{
    return asfloat(u);
}
