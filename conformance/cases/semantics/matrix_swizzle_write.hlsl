// description = """
// A multi-component matrix swizzle is an l-value: m._m12_m21 = (7, 8) writes row 1 column 2
// and row 2 column 1 (zero-based _mRC names)."""
// function = "M"
// tags = ["semantics", "swizzle", "matrix", "lvalue"]
// [inputs.x]
// values = [1.0, 2.0]
// [expect.values]
// r = [[1.0, 1.0, 1.0, 1.0, 1.0, 7.0, 1.0, 8.0, 1.0], [2.0, 2.0, 2.0, 2.0, 2.0, 7.0, 2.0, 8.0, 2.0]]
float3x3 Mk(float x)
{
    float3x3 m = x;
    m._m12_m21 = float2(7.0f, 8.0f);
    return m;
}

float Flat(float3x3 m, int i)
{
    return m[i / 3][i % 3];
}

void M(float x, out float r[9])
{
    float3x3 m = Mk(x);
    [unroll] for (int i = 0; i < 9; ++i)
        r[i] = Flat(m, i);
}
