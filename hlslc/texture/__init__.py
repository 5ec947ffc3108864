"""Textures and samplers: a D3D-faithful NumPy sampling reference and its GL counterpart.

Stage: runtime library, below the runtimes (hlslc.run) and above the value helpers; it never
imports the front end.  Modules: `formats` (DXGI formats and the D3D11.3 conversion rules),
`sampler` (D3D sampler descriptors, from Python or TOML/JSON files), `texture` (a texture
resource: kind, format, mips), `address` (texel addressing, fixed-point snapping, cube faces),
`sample` (vectorized Sample/SampleLevel/SampleGrad/SampleCmp/Gather/Load/GetDimensions),
`gl` (the matching moderngl/OpenGL objects).  docs/textures.md states the rules and the
measured GL tolerances.
"""
