// description = """
// A switch inside a loop: break leaves the switch, continue the loop (skipping the code after
// the switch), a nested loop's break leaves only that loop.  Expected values from a by-hand
// trace of four iterations per lane (r doubles after each iteration that does not continue)."""
// function = "F"
// tags = ["semantics", "switch", "loop", "continue", "break", "divergence"]
// [inputs.x]
// values = [-3, -1, 0, 1, 2, 4, 6]
// [expect.values]
// return = [308002, 88212, 22420, 46462, 111660, 66056, 155600]
int F(int x)
{
    int r = 0;
    for (int i = 0; i < 4; ++i)
    {
        switch (x + i)
        {
            case 0: r += 1; break;
            case 1: case 2: r += 2;
            case 6: if (i == 2) continue; r += 100; break;
            default:
                for (int k = 0; k < 3; ++k) { if (k == 1) break; r += 1000; }
                r += 10000; break;
            case 4: { r += 7; }
        }
        r *= 2;
    }
    return r;
}
