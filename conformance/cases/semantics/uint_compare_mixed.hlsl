// description = """
// Comparing int with uint converts the int to uint (C rules): -1 < 1u is false, because
// (uint)-1 is 4294967295."""
// function = "C"
// tags = ["semantics", "conversion", "uint"]
// [inputs.a]
// values = [-1, 1, 0]
// [inputs.b]
// values = [1, 1, 4294967295]
// [expect.values]
// return = [false, false, true]
bool C(int a, uint b)
{
    return a < b;
}
