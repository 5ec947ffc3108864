// description = """
// switch with fallthrough (C semantics: execution starts at the matching label, or at default
// when none matches, wherever default stands, and runs on until a break), a constant
// expression label (2 * 3 + 1) and a last group without break.  Expected values worked by hand
// from those rules."""
// function = "F"
// tags = ["semantics", "switch", "fallthrough", "divergence"]
// [inputs.x]
// values = [-2, 0, 1, 2, 3, 5, 6, 7, 8]
// [expect.values]
// return = [110, 1, 112, 112, 110, 100, 110, -7, 110]
int F(int x)
{
    int r = 0;
    switch (x)
    {
        case 0: r = 1; break;
        case 1:
        case 2: r = 2;
        default: r += 10;
        case 5: r += 100; break;
        case 2 * 3 + 1: r = -7;
    }
    return r;
}
