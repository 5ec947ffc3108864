// description = """
// Prefix and postfix ++/-- yield the new and the old value."""
// function = "Inc"
// tags = ["semantics", "increment"]
// [inputs.x]
// values = [5, -1]
// [expect.values]
// pre = [6, 0]
// post = [5, -1]
// final = [6, 0]
void Inc(int x, out int pre, out int post, out int final)
{
    int a = x;
    int b = x;
    pre = ++a;
    post = b++;
    final = b;
}
