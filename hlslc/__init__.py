"""hlslc: an HLSL transpiler (to GLSL and NumPy) and conformance harness.

Stages, in order: `preprocess` -> `front.parser` -> `front.lower` -> `ir` -> `passes` ->
`back.glsl` / `back.numpy` -> `run.gl` / `run.np`.  `hlslc.compiler` ties them together.
"""

__version__ = "0.1.0"
