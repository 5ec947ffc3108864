"""Frame resources with dirty flags (hlslc/scene/frames.py), as the seed notes describe.

Counting tests use the layouts of Default.hlsl's cbuffers and a recording upload; the GL test
reads the uniform buffers back and checks them against `pack_cbuffer` of the values, and that
every resource's fence is waited on before it is written again.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from hlslc.compiler import Options, compile_file
from hlslc.layout import data_mask, layout_module, pack_cbuffer
from hlslc.scene.frames import FrameResources
from hlslc.scene.schema import load_scene

SCENES = os.path.join(os.path.dirname(__file__), "..", "reference", "scenes")
SIZE = (64, 48)


def _layouts():
    m = compile_file("reference/Default.hlsl", Options(entry="PS", profile="ps_5_0")).module
    return {lay.name: lay for lay in layout_module(m)}


def _run(scene, frames, n=3, change=None):
    sent = []
    fr = FrameResources(_layouts(), n, lambda k, slot, data: sent.append((k, slot, len(data))))
    for f in range(frames):
        if change is not None:
            change(f, scene)
        fr.begin(f, scene.at(f / scene.fps), SIZE, f / scene.fps, 1 / scene.fps)
    return fr, sent


def test_unchanged_scene_uploads_only_per_pass_after_n_frames():
    scene = load_scene(os.path.join(SCENES, "litcolumns.toml"))
    lay = _layouts()
    pass_bytes = lay["cbPass"].size
    obj_bytes, mat_bytes = lay["cbPerObject"].size, lay["cbMaterial"].size
    fr, sent = _run(scene, 7)
    everything = pass_bytes + len(scene.objects) * obj_bytes + len(scene.materials) * mat_bytes
    # Each of the 3 resources receives every object and material once, then only cbPass.
    assert fr.uploads == [everything] * 3 + [pass_bytes] * 4
    for k in range(3):
        assert {s for kk, s, _ in sent if kk == k} >= {("object", i)
                                                        for i in range(len(scene.objects))}


def test_a_change_reaches_every_frame_resource_within_n_frames():
    scene = load_scene(os.path.join(SCENES, "litcolumns.toml"))

    def change(f, s):
        if f == 5:
            s.materials["stone0"].roughness = 0.9

    for n in (2, 3, 4):
        fr, sent = _run(scene, 12, n, change)
        got = [(k, f) for f, keys in enumerate(fr.written) for k in keys
               if k == ("material", "stone0") and f >= 5]
        frames = [f for _, f in got]
        assert frames == list(range(5, 5 + n))  # N consecutive frames, then clean again
        assert {f % n for f in frames} == set(range(n))  # each resource exactly once
        scene.materials["stone0"].roughness = 0.3


def test_animated_object_is_uploaded_every_frame_and_nothing_else():
    scene = load_scene(os.path.join(SCENES, "local_lights.toml"))
    lay = _layouts()
    fr, _ = _run(scene, 8)
    # The animation moves a light (cbPass), so after the warm-up only cbPass is sent.
    assert fr.uploads[3:] == [lay["cbPass"].size] * 5
    assert all(keys == [("pass",)] for keys in fr.written[3:])


@pytest.mark.gl
def test_gl_frame_resources_hold_packed_bytes_and_wait_on_fences():
    from hlslc.run.gl import compile_pair
    from hlslc.scene import render
    from hlslc.scene.specialize import plan

    scene = load_scene(os.path.join(SCENES, "local_lights.toml"))
    p = plan(scene)
    out = render.render_gl(scene, p, SIZE, frames=5)
    assert len(out.images) == 5 and out.uploads[3:] == [out.uploads[3]] * 2
    # The light moved: frames differ (the animation reached the GPU).
    assert np.abs(out.images[0] - out.images[2]).max() > 0.05

    from hlslc.run.gl import get_context
    from hlslc.scene.frames import GLFrameResources

    vs, ps = compile_pair(render.compile_entry(render.DEFAULT_SHADER, "VS", p.defines),
                          render.compile_entry(render.DEFAULT_SHADER, "PS", p.defines))
    fr = GLFrameResources(get_context(), vs, ps, 3)
    try:
        for f in range(6):
            state = p.scene(scene.at(f / scene.fps))
            k = fr.begin(f, state, SIZE, f / scene.fps, 0.0)
            lay = fr.layouts["cbPass"]
            want = pack_cbuffer(lay, {m.name: v for m, v in
                                      ((m, state.cb_pass(*SIZE, f / scene.fps, 0.0)
                                        .get(m.name)) for m in lay.members) if v is not None},
                                partial=True)
            got = fr.buffers[(k, ("pass",))].read()
            mask = data_mask(lay)[:len(want)]  # data bytes (padding is poisoned)
            assert mask.sum() > 1000
            assert np.array_equal(np.frombuffer(got, np.uint8)[mask],
                                  np.frombuffer(want, np.uint8)[mask])
            fr.fence(k)
        assert fr.waits == 3  # frames 3, 4, 5 reuse resources 0, 1, 2 after their fences
    finally:
        fr.release()
