// description = """
// int -> float rounds to nearest even: 16777217 -> 16777216 (float32 has a 24-bit
// significand); INT_MAX -> 2147483648.0."""
// function = "ToFloat"
// tags = ["semantics", "conversion"]
// [inputs.i]
// values = [16777217, -16777217, 2147483647, 3, -1]
// [expect.values]
// return = [16777216.0, -16777216.0, 2147483648.0, 3.0, -1.0]
float ToFloat(int i)
{
    return (float)i;
}
