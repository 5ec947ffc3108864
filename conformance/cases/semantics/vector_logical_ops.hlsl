// description = """
// && and || on bool vectors are component-wise (HLSL before 2021 has no short circuit on
// vectors), ! too."""
// function = "Logic"
// tags = ["semantics", "logical", "vector"]
// [inputs.a]
// values = [[true, false, true], [false, false, true]]
// [inputs.b]
// values = [[true, true, false], [false, true, true]]
// [expect.values]
// both = [[true, false, false], [false, false, true]]
// either = [[true, true, true], [false, true, true]]
// nota = [[false, true, false], [true, true, false]]
void Logic(bool3 a, bool3 b, out bool3 both, out bool3 either, out bool3 nota)
{
    both = a && b;
    either = a || b;
    nota = !a;
}
