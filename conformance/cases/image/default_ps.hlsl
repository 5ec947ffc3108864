// description = """
// Default.hlsl (Luna's per-pixel Blinn-Phong, three directional lights) rendered on GL and
// shaded by the NumPy backend over the G-buffer GL rasterized, against the float64 PS."""
// kind = "image"
// source = "../../../reference/Default.hlsl"
// vs = "VS"
// ps = "PS"
// scene = "reference"
// size = [64, 48]
// tags = ["image", "reference", "blinn-phong"]
// [[compare]]
// rule = "abs 0.002"
// source = "measured: docs/glsl.md reports a worst 232 ULP (~1.4e-5 of a value near 1) on llvmpipe for this scene; 0.002 (half of 1/255) keeps a wide margin and still flags a visible error"
