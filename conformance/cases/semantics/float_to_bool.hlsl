// description = """
// float -> bool is x != 0: 0.5, -3 and NaN are true (NaN != 0 holds), +0 and -0 are false;
// bool -> float/int gives 1 or 0."""
// function = "B"
// tags = ["semantics", "conversion", "bool"]
// [inputs.x]
// values = [0.0, 0.5, -0.0, nan, -3.0, 1e-30]
// [expect.values]
// b = [false, true, false, true, true, true]
// f = [0.0, 1.0, 0.0, 1.0, 1.0, 1.0]
// i = [0, 1, 0, 1, 1, 1]
void B(float x, out bool b, out float f, out int i)
{
    b = (bool)x;
    f = (float)b;
    i = (int)b;
}
