// description = """
// asuint(double d, out uint lo, out uint hi) splits a double's 64 bits into its low and high
// words; asdouble(lo, hi) joins them again (HLSL reference).  d = x + x * 2^-28 is exact in
// double for these float32-exact inputs (52 significant bits), and its low word is not 0.
// Expected words from the IEEE 754 binary64 encodings (Python's struct)."""
// function = "F"
// tags = ["intrinsic", "asuint", "asdouble", "double", "bits"]
// dtypes = ["float64"]
// [inputs.x]
// values = [1.0, -2.5, 0.375, 1048576.0, -7.25]
// [expect.values]
// lo = [16777216, 20971520, 25165824, 16777216, 30408704]
// hi = [1072693248, 3221487616, 1071120384, 1093664768, 3223126016]
// back = [1.0000000037252903, -2.5000000093132257, 0.37500000139698386, 1048576.00390625, -7.250000027008355]
// [xfail]
// glslang = "glslang 12's HLSL front end has no 3-argument asuint(double, out uint, out uint) ('asuint' : no matching overloaded function found)"
void F(double x, out uint lo, out uint hi, out double back)
{
    double d = x + x * 3.7252902984619140625e-09l;
    asuint(d, lo, hi);
    back = asdouble(lo, hi);
}
