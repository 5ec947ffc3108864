// description = """
// D3D shifts use only the low 5 bits of the shift amount (D3D11.3 functional spec,
// ishl/ishr: 'only the lower 5 bits of src1 are used'): 1 << 33 = 2, -8 >> 35 = -1
// (arithmetic), x << 64 = x."""
// function = "Shift"
// tags = ["semantics", "int", "shift"]
// [inputs.a]
// values = [1, 1, 1, -8, -8, 12345]
// [inputs.b]
// values = [0, 31, 33, 1, 35, 64]
// [expect.values]
// l = [1, -2147483648, 2, -16, -64, 12345]
// r = [1, 0, 0, -4, -1, 12345]
void Shift(int a, int b, out int l, out int r)
{
    l = a << b;
    r = a >> b;
}
