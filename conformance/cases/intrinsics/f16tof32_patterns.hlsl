// description = """
// f16tof32: the float of the binary16 in the low 16 bits (exact; the high bits are ignored):
// 0x3C00 = 1, 0x7BFF = 65504, 0x0001 = 2^-24 (the smallest denormal), 0x03FF the largest
// denormal, 0x0400 = 2^-14, 0x7C00 = +inf, 0x3555 = 0.333251953125, 0x13C00 -> 0x3C00."""
// function = "F"
// tags = ["intrinsic", "f16tof32", "half"]
// [inputs.h]
// values = [0, 32768, 15360, 49152, 31743, 1, 1023, 1024, 31744, 13653, 80896]
// [expect.values]
// return = [0.0, -0.0, 1.0, -2.0, 65504.0, 5.960464477539063e-08, 6.097555160522461e-05, 6.103515625e-05, inf, 0.333251953125, 1.0]
float F(uint h)
{
    return f16tof32(h);
}
