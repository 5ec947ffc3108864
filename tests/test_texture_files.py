"""Textures from files: OpenEXR images through `hlslc eval --texture NAME=file.exr`.

The files are written here with the OpenEXR package from values chosen by hand, so the
expected texels are those values (float32: EXR's float and half pixels are kept exactly) and
mip 1 is their 2x2 box average computed here in float64 (D3D leaves mip generation to the
application; hlslc's rule is the box filter of docs/textures.md).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest


@pytest.fixture
def exr(need_module):
    return need_module("OpenEXR")  # in the test extras (and hlslc's [exr] extra)

SHADER = """
Texture2D gHdr : register(t0);
float4 Texel(int2 p, int mip) { return gHdr.Load(int3(p, mip)); }
"""


def _hlslc(*args, cwd):
    return subprocess.run([sys.executable, "-m", "hlslc", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def _write(exr, path, channels):
    header = {"compression": exr.ZIP_COMPRESSION, "type": exr.scanlineimage}
    exr.File(header, channels).write(str(path))


def _eval(tmp_path, spec, p, mip):
    (tmp_path / "t.hlsl").write_text(SHADER)
    np.savez(tmp_path / "in.npz", p=p, mip=np.full(len(p), mip, np.int32))
    return _hlslc("eval", "t.hlsl", "-F", "Texel", "--inputs", "in.npz", "--texture", spec,
                  "-o", "out.npz", "--force", cwd=tmp_path)


def test_exr_rgba_float_texels_and_box_mip(tmp_path, exr):
    # HDR values above 1 and below 0 (an UNORM path would clamp them): 4x4 RGBA
    y, x = np.mgrid[0:4, 0:4].astype(np.float64)
    rgba = np.stack([x * 1.5 - 2, y * 100.25, x * y / 8, np.full((4, 4), 0.5)], -1)
    _write(exr, tmp_path / "hdr.exr", {"RGBA": rgba.astype(np.float32)})
    p = np.array([[0, 0], [3, 0], [1, 2], [3, 3]], np.int32)
    r = _eval(tmp_path, "gHdr=hdr.exr", p, 0)
    assert r.returncode == 0, r.stderr
    got = np.load(tmp_path / "out.npz")["return"]
    assert np.array_equal(got, rgba[p[:, 1], p[:, 0]].astype(np.float32))  # row 0 = top
    r = _eval(tmp_path, "gHdr=hdr.exr", np.array([[0, 0], [1, 1]], np.int32), 1)
    assert r.returncode == 0, r.stderr
    got = np.load(tmp_path / "out.npz")["return"]
    box = rgba.reshape(2, 2, 2, 2, 4).mean(axis=(1, 3))  # (2, 2, 4): the 2x2 box average
    assert np.abs(got - box[[0, 1], [0, 1]]).max() <= 2e-7 * np.abs(box).max()


def test_exr_half_channels_missing_ones_and_half_format(tmp_path, exr):
    # an R-only half-float file: the absent channels read 0 (G, B) and 1 (A)
    r_ = np.array([[0.25, 65504.0], [-3.5, 1e-3]], np.float16)
    _write(exr, tmp_path / "ra.exr", {"R": r_})
    p = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], np.int32)
    r = _eval(tmp_path, "gHdr=ra.exr", p, 0)
    assert r.returncode == 0, r.stderr
    got = np.load(tmp_path / "out.npz")["return"]
    want = np.zeros((4, 4), np.float32)
    want[:, 0] = r_[p[:, 1], p[:, 0]]
    want[:, 3] = 1.0
    assert np.array_equal(got, want)
    r = _eval(tmp_path, "gHdr=ra.exr:R16G16B16A16_FLOAT", p, 0)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(np.load(tmp_path / "out.npz")["return"], want)


def test_exr_errors(tmp_path, exr):
    _write(exr, tmp_path / "a.exr", {"R": np.zeros((2, 2), np.float32)})
    r = _eval(tmp_path, "gHdr=a.exr:R8G8B8A8_UNORM", np.zeros((1, 2), np.int32), 0)
    assert r.returncode == 1
    assert "an EXR file gives float texels: use one of R32G32B32A32_FLOAT" in r.stderr
    (tmp_path / "bad.exr").write_bytes(b"not an exr file")
    r = _eval(tmp_path, "gHdr=bad.exr", np.zeros((1, 2), np.int32), 0)
    assert r.returncode == 1 and "cannot read EXR image 'bad.exr'" in r.stderr
    assert "Traceback" not in r.stderr
