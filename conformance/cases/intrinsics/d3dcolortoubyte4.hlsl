// description = """
// D3DCOLORtoUBYTE4(c) = int4(c.zyxw * 255.001953) (HLSL reference; the swizzle turns an RGBA
// colour into D3DCOLOR's BGRA byte order; truncation, so 1.0 -> 255 and 0.5 -> 127)."""
// function = "F"
// tags = ["intrinsic", "D3DCOLORtoUBYTE4", "colour"]
// [inputs.c]
// values = [[1.0, 0.5, 0.0, 0.25], [0.2, 0.4, 0.6, 0.8], [1.0, 1.0, 1.0, 1.0]]
// [expect.values]
// return = [[0, 127, 255, 63], [153, 102, 51, 204], [255, 255, 255, 255]]
int4 F(float4 c)
{
    return D3DCOLORtoUBYTE4(c);
}
