// description = """
// uint x / 0 and x % 0 give 0xFFFFFFFF (D3D11.3 functional spec, udiv: 'divide by zero ...
// 0xffffffff' for both quotient and remainder); ordinary lanes divide normally."""
// function = "DivMod"
// tags = ["semantics", "uint", "division", "zero"]
// [inputs.a]
// values = [7, 4294967295, 0, 12345]
// [inputs.b]
// values = [0, 0, 0, 16]
// [expect.values]
// q = [4294967295, 4294967295, 4294967295, 771]
// r = [4294967295, 4294967295, 4294967295, 9]
void DivMod(uint a, uint b, out uint q, out uint r)
{
    q = a / b;
    r = a % b;
}
