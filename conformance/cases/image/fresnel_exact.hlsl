// description = """
// FresnelExact.hlsl (Default.hlsl with the exact unpolarized Fresnel equations instead of
// Schlick's) rendered on GL against the NumPy PS on the same G-buffer."""
// kind = "image"
// source = "../../../reference/FresnelExact.hlsl"
// vs = "VS"
// ps = "PS"
// scene = "reference"
// size = [64, 48]
// tags = ["image", "reference"]
// [[compare]]
// rule = "abs 0.002"
// source = "measured: docs/glsl.md reports a worst 232 ULP (~1.4e-5 of a value near 1) on llvmpipe for the reference scene; 0.002 (half of 1/255) keeps a wide margin and still flags a visible error"
