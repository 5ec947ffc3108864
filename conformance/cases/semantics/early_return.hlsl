// description = """
// Early returns under divergent conditions: each lane leaves at its own return statement,
// and later statements do not run for it."""
// function = "Classify"
// tags = ["semantics", "return", "divergence"]
// [inputs.x]
// values = [-5.0, 0.0, 0.5, 3.0, 100.0]
// [expect.values]
// return = [-1.0, 0.0, 0.25, 9.0, 1000.0]
float Classify(float x)
{
    if (x < 0.0f)
        return -1.0f;
    if (x == 0.0f)
        return 0.0f;
    float y = x * x;
    if (y > 50.0f)
        return 1000.0f;
    return y;
}
