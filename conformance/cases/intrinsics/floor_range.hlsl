// description = """
// floor over +-2^24 and halves: every float32 rounds exactly; ties and values above 2^23
// (already integers) included."""
// function = "F"
// tags = ["intrinsic", "floor"]
// [inputs.x]
// values = [0.5, 1.5, 2.5, -0.5, -1.5, -2.5, 0.49999997, -0.49999997, 8388607.5, -8388607.5, 8388608.0, 16777215.0, 1e+30, -1e+30, 3.0000002, -3.0000002, 1.0, -1.0, 0.0, -0.0]
// [expect]
// oracle = "numpy:floor"
// [[compare]]
// rule = "exact"
// source = "D3D defines the result exactly (no rounding: a selection, comparison or sign operation)"
float F(float x)
{
    return floor(x);
}
