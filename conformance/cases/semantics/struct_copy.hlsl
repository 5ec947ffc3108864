// description = """
// Assigning a struct copies it: changing the copy leaves the original as it was."""
// function = "Copy"
// tags = ["semantics", "struct"]
// [inputs.x]
// values = [1.0, 2.0]
// [expect.values]
// a = [1.0, 2.0]
// b = [10.0, 10.0]
struct P
{
    float v;
    float w;
};

void Copy(float x, out float a, out float b)
{
    P p;
    p.v = x;
    p.w = 0.0f;
    P q = p;
    q.v = 10.0f;
    a = p.v;
    b = q.v;
}
