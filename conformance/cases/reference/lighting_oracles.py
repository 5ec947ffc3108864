"""Case-local oracle wrappers for the reference-library cases of this folder.

Each wrapper adapts the flat leaves the harness hands an oracle (input leaves gathered into
dicts by prefix, uniforms by name) to the hand-written float64 oracles of
`reference/oracles.py`; none of them computes anything itself.
"""

import numpy as np

from hlslc.reference import oracles

SHADOW = np.array([1.0, 0.75, 0.5])  # the shadowFactor the wrapper HLSL passes


def lighting(mat, pos, normal, to_eye, *lights, num_dir=0, num_point=0, num_spot=0):
    """ComputeLighting(gL, mat, pos, normal, toEye, float3(1, 0.75, 0.5)) of the case."""
    return oracles.compute_lighting(list(lights), mat, pos, normal, to_eye, SHADOW,
                                    num_dir, num_point, num_spot)


def directional(L, mat, normal, to_eye):
    return oracles.compute_directional_light(L, mat, normal, to_eye)


def point(L, mat, pos, normal, to_eye):
    return oracles.compute_point_light(L, mat, pos, normal, to_eye)


def spot(L, mat, pos, normal, to_eye):
    return oracles.compute_spot_light(L, mat, pos, normal, to_eye)


def blinn_phong(strength, light_vec, normal, to_eye, mat):
    return oracles.blinn_phong(strength, light_vec, normal, to_eye, mat)


def vertex(pos_l, normal_l, world, view_proj, inverse_transpose=False):
    """Default.hlsl / NormalTransform.hlsl VS: the VertexOut fields as output leaves."""
    out = oracles.vs(pos_l, normal_l, world, view_proj,
                     inverse_transpose_normals=inverse_transpose)
    return {f"return.{k}": v for k, v in out.items()}


def pixel(pos_w, normal_w, eye, ambient, albedo, r0, roughness, *lights,
          num_dir=3, num_point=0, num_spot=0, **kw):
    """Default.hlsl PS over (PosW, NormalW) with the case's cbuffer values."""
    cb_material = {"gDiffuseAlbedo": albedo, "gFresnelR0": r0, "gRoughness": roughness}
    cb_pass = {"gEyePosW": eye, "gAmbientLight": ambient, "gLights": list(lights)}
    return oracles.ps(pos_w, normal_w, cb_material, cb_pass, num_dir, num_point, num_spot, **kw)
