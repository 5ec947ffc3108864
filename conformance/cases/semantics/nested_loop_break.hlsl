// description = """
// break leaves only the innermost loop; the outer loop goes on."""
// function = "Nest"
// tags = ["semantics", "loop", "break"]
// [inputs.n]
// values = [0, 1, 3, 4]
// [expect.values]
// return = [0, 1, 9, 16]
int Nest(int n)
{
    int c = 0;
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < 100; ++j)
        {
            if (j >= n)
                break;
            c++;
        }
    }
    return c;
}
