// description = """
// float -> int conversion truncates toward zero (D3D ftoi: round toward zero): 2.7 -> 2,
// -2.7 -> -2, -0.5 -> 0."""
// function = "ToInt"
// tags = ["semantics", "conversion"]
// [inputs.x]
// values = [2.7, -2.7, 0.5, -0.5, 1000000.75, -0.0, 7.999999]
// [expect.values]
// return = [2, -2, 0, 0, 1000000, 0, 7]
int ToInt(float x)
{
    return (int)x;
}
