// description = """
// A local array written and read at indices that vary per lane."""
// function = "Arr"
// tags = ["semantics", "array", "index"]
// [inputs.i]
// values = [0, 1, 2, 3]
// [inputs.x]
// values = [1.0, 2.0, 3.0, 4.0]
// [expect.values]
// return = [1.0, 12.0, 23.0, 34.0]
float Arr(int i, float x)
{
    float a[4] = { 0.0f, 10.0f, 20.0f, 30.0f };
    a[i] += x;
    return a[i];
}
