// description = """
// continue in a do/while jumps to the condition test (C semantics), which must still run:
// the loop ends when the counter reaches the bound."""
// function = "Count"
// tags = ["semantics", "loop", "continue", "do-while"]
// [inputs.n]
// values = [1, 3, 4, 8]
// [expect.values]
// return = [1, 2, 2, 4]
int Count(int n)
{
    int i = 0;
    int odd = 0;
    do
    {
        i++;
        if ((i & 1) == 0)
            continue;
        odd++;
    } while (i < n);
    return odd;
}
