// description = """
// Default.hlsl with 1 directional, 4 point and 4 spot lights (the many_lights scene; point
// and spot lights with limited range, so the early return and attenuation edges show in the
// image) on GL against the NumPy PS."""
// kind = "image"
// source = "../../../reference/Default.hlsl"
// vs = "VS"
// ps = "PS"
// scene = "many_lights"
// size = [64, 48]
// defines = { NUM_DIR_LIGHTS = "1", NUM_POINT_LIGHTS = "4", NUM_SPOT_LIGHTS = "4" }
// tags = ["image", "reference"]
// [[compare]]
// rule = "abs 0.002"
// source = "measured: docs/glsl.md reports a worst 232 ULP (~1.4e-5 of a value near 1) on llvmpipe for the reference scene; 0.002 (half of 1/255) keeps a wide margin and still flags a visible error"
