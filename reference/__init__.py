"""The reference shading library: Luna chapter 8's lighting model in HLSL, plus oracles.

- `LightingUtil.hlsl` -- Light/Material, attenuation, Schlick and exact Fresnel, Blinn-Phong,
  directional/point/spot lights, ComputeLighting (light counts set by NUM_*_LIGHTS).
- `Common.hlsli` -- what the shaders share: cbMaterial, cbPass (16 lights), VertexIn.
- `Default.hlsl` -- per-pixel lighting (VS/PS), normals by the world matrix (uniform scale).
- `NormalTransform.hlsl` -- the same with normals by the inverse transpose.
- `PerVertex.hlsl` -- per-vertex (Gouraud) lighting.
- `FresnelExact.hlsl` -- Default.hlsl with the exact Fresnel equations (FRESNEL_EXACT=1).
- `oracles.py` -- hand-written float64 NumPy versions of all of the above (never hlslc's).
- `scene.py` -- the reference scene (camera, lights, material, sphere + ground).
"""

from __future__ import annotations

from pathlib import Path

REFERENCE_DIR = Path(__file__).resolve().parent

SHADERS = ("Default.hlsl", "NormalTransform.hlsl", "PerVertex.hlsl", "FresnelExact.hlsl")


def shader_path(name: str) -> Path:
    """The path of one of the library's HLSL files, e.g. shader_path('Default.hlsl')."""
    path = REFERENCE_DIR / name
    if not path.is_file():
        raise FileNotFoundError(f"no reference shader named {name!r} in {REFERENCE_DIR}")
    return path
