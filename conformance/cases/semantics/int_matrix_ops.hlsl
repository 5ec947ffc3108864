// description = """
// Integer matrices: construction, a row store, an element store, component-wise * and +,
// mul (row by column) and a uint matrix splat.  GLSL has no integer matrices, so hlslc holds
// them as arrays of row vectors there; expected values worked by hand from the HLSL rules:
// for x = 1, m = {1,1; 2,3}, n = m*2+1 = {3,3; 5,7}, n[1] = n[0]-m[1] = {1,0},
// n._m01 = 7, mul(m, n) = {4,7; 9,14}; the other lanes likewise (checked against NumPy int64)."""
// function = "F"
// tags = ["semantics", "matrix", "integer"]
// [inputs.x]
// values = [1, -2, 0]
// [expect.values]
// a = [4, 1, -1]
// b = [9, -21, -1]
// c = [7, -14, 0]
// d = [15, 15, 15]
// [xfail]
// glslang = "glslang 12's HLSL front end has no mul overload for integer matrices ('mul' : no matching overloaded function found); DXC and FXC accept it"
void F(int x, out int a, out int b, out int c, out uint d)
{
    int2x2 m = { x, 1, 2, 3 };
    int2x2 n = m * 2 + 1;
    n[1] = n[0] - m[1];
    n._m01 = 7;
    int2x2 p = mul(m, n);
    a = p[0][0];
    b = p._m10;
    c = p[0].y;
    uint2x2 u = 5u;
    d = u[1][1] * 3u;
}
