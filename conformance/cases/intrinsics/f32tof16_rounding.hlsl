// description = """
// f32tof16: the IEEE binary16 bits of a float in the low 16 bits, rounded to nearest even:
// 65504 is the largest half (0x7BFF), 65520 is the tie between 65504 and 2^16 and rounds to
// even (+inf, 0x7C00), 65519 rounds down; 1e-7 is a half denormal (2 * 2^-24); 2^-14 is the
// smallest normal half (0x0400); 0.1 = 0x2E66; 1e10 overflows to +inf."""
// function = "F"
// tags = ["intrinsic", "f32tof16", "half", "rounding"]
// [inputs.x]
// values = [0.0, -0.0, 1.0, -2.0, 65504.0, 65520.0, 65519.0, 1.0e-7, 6.103515625e-05, 0.1, 1.0e10]
// [expect.values]
// return = [0, 32768, 15360, 49152, 31743, 31744, 31743, 2, 1024, 11878, 31744]
uint F(float x)
{
    return f32tof16(x);
}
