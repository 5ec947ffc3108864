// description = """
// A for loop with continue (skip odd i) and break (stop when the sum passes the limit), per
// lane with different limits: sums of even i below the first crossing."""
// function = "Sum"
// tags = ["semantics", "loop", "break", "continue", "divergence"]
// [inputs.limit]
// values = [0, 5, 10, 100, 1000]
// [expect.values]
// return = [2, 6, 12, 110, 110]
int Sum(int limit)
{
    int s = 0;
    for (int i = 0; i < 21; ++i)
    {
        if ((i & 1) != 0)
            continue;
        s += i;
        if (s > limit)
            break;
    }
    return s;
}
