// description = """
// PerVertex.hlsl (Gouraud: the lighting model evaluated per vertex in the VS, the colour
// interpolated) rendered on GL against the NumPy PS over the same G-buffer; the PS only
// passes the interpolated colour, so the check covers the VS's lighting through
// interpolation."""
// kind = "image"
// source = "../../../reference/PerVertex.hlsl"
// vs = "VS"
// ps = "PS"
// scene = "reference"
// size = [64, 48]
// tags = ["image", "reference"]
// [[compare]]
// rule = "abs 0.002"
// source = "measured: docs/glsl.md reports a worst 232 ULP (~1.4e-5 of a value near 1) on llvmpipe for the reference scene; 0.002 (half of 1/255) keeps a wide margin and still flags a visible error"
