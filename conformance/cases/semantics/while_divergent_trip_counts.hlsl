// description = """
// A while loop whose trip count differs per lane (Collatz steps of n, capped at 200): lanes
// retire at different iterations."""
// function = "Steps"
// tags = ["semantics", "loop", "divergence"]
// [inputs.n]
// values = [1, 2, 3, 6, 7, 27, 97, 871]
// [expect.values]
// return = [0, 1, 7, 8, 16, 111, 118, 178]
int Steps(int n)
{
    int s = 0;
    while (n != 1 && s < 200)
    {
        n = (n % 2 == 0) ? n / 2 : 3 * n + 1;
        s++;
    }
    return s;
}
