// description = """
// isfinite(x) is true for every value but +-inf and NaN; subnormals and zeros are finite."""
// function = "F"
// tags = ["semantics", "isfinite", "intrinsic"]
// [inputs.x]
// values = [0.0, -0.0, 1e-40, 3.4e+38, inf, -inf, nan]
// [expect.values]
// return = [true, true, true, true, false, false, false]
bool F(float x)
{
    return isfinite(x);
}
