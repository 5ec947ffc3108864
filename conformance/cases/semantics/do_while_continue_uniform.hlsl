// description = """
// continue in a do/while whose condition does not vary across lanes (a constant bound): the
// condition must still run after continue, or the loop never ends."""
// function = "Count"
// tags = ["semantics", "loop", "continue", "do-while", "uniform"]
// [inputs.x]
// values = [1.0, 2.0, 3.0]
// [expect.values]
// return = [3.0, 6.0, 9.0]
float Count(float x)
{
    int i = 0;
    float s = 0.0f;
    do
    {
        i++;
        if (i == 2)
            continue;
        s += x;
    } while (i < 4);
    return s;
}
