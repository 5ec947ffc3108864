"""`hlslc bench figures` (hlslc/bench/figures.py): the images are written and their numbers
are sane, at a tiny resolution.

The dependency-free path (`plots=False`: zlib PNGs, no matplotlib) is what is checked; the
PNGs are decoded here by a separate minimal reader (chunk CRCs, IHDR, filter-0 rows).  The
error bounds asserted are the measured ones with margin (the GLSL 4.30 table gives no bound
for a whole shader; see docs/glsl.md): at 640x480 GL's worst is ~232 ULP, p99.9 ~69, median
~0.75; NumPy float32's worst ~125 ULP.  The matplotlib figures are checked only where
matplotlib is installed (the optional extra `plots`).
"""

from __future__ import annotations

import math
import struct
import sys
import zlib

import numpy as np
import pytest

from hlslc.bench import figures


def read_png(path) -> np.ndarray:
    """(H, W, 3) uint8 from an 8-bit RGB PNG whose rows all use filter 0."""
    with open(path, "rb") as fh:
        data = fh.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, chunks = 8, []
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        tag, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert crc == zlib.crc32(tag + body) & 0xFFFFFFFF, tag
        chunks.append((tag, body))
        pos += 12 + n
    assert [t for t, _ in chunks][0] == b"IHDR" and chunks[-1][0] == b"IEND"
    w, h, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", chunks[0][1])
    assert (depth, color, interlace) == (8, 2, 0)
    raw = zlib.decompress(b"".join(b for t, b in chunks if t == b"IDAT"))
    rows = np.frombuffer(raw, np.uint8).reshape(h, 1 + 3 * w)
    assert not rows[:, 0].any()
    return rows[:, 1:].reshape(h, w, 3)


def test_png_writer_round_trips(tmp_path):
    rgb = np.random.default_rng(0).integers(0, 256, (7, 5, 3), dtype=np.uint8)
    figures.write_png(tmp_path / "x.png", rgb)
    assert np.array_equal(read_png(tmp_path / "x.png"), rgb)


def test_heat_colour_scale():
    ulps = np.array([[0.0, figures.LOW_ULP, 2.0, 16.0, 256.0, np.nan]])
    rgb = figures.heat_rgb(ulps, high=256.0)
    assert rgb.shape == (1, 6, 3)
    stops = figures._STOPS.astype(np.uint8)
    assert (rgb[0, 0] == stops[0]).all() and (rgb[0, 1] == stops[0]).all()  # clipped below
    assert (rgb[0, 4] == stops[-1]).all()
    assert (rgb[0, 5] == 255).all()  # no surface: background
    # viridis brightens monotonically along the scale (green channel here)
    assert rgb[0, 1, 1] < rgb[0, 2, 1] < rgb[0, 3, 1] < rgb[0, 4, 1]


def test_fresnel_curves_physics():
    fres = figures.fresnel_curves(samples=91)
    assert fres.oracle_gap < 1e-12  # hlslc's NumPy backend vs the hand-written oracles
    r0 = np.array(fres.r0)
    # Normal incidence: both are R0 by construction; grazing incidence: total reflection.
    np.testing.assert_allclose(fres.schlick[:, 0], r0, rtol=1e-12)
    np.testing.assert_allclose(fres.exact[:, 0], r0, rtol=1e-12)
    np.testing.assert_allclose(fres.schlick[:, -1], 1.0, rtol=1e-12)
    np.testing.assert_allclose(fres.exact[:, -1], 1.0, rtol=1e-9)
    # For the dielectrics of the scene (R0 <= 0.08), Schlick stays within a few percent.
    for r, gap, angle in figures.fresnel_summary(fres):
        assert 0.0 < gap < (0.1 if r <= 0.08 else 0.5) and 60.0 < angle < 90.0


@pytest.mark.gl
def test_figures_written_and_errors_sane(tmp_path):
    w, h = 80, 60
    res, fres, paths = figures.make(str(tmp_path), w, h, plots=False)
    assert sorted(paths) == ["gl", "numpy32", "renders"]
    for key in ("gl", "numpy32"):
        img = read_png(paths[key])
        assert img.shape == (h, w, 3)
        background = np.isnan(res.maps[key].ulps)
        assert (img[background] == 255).all() and 0.3 < background.mean() < 0.7
    assert read_png(paths["renders"]).shape == (h, 2 * w + 4, 3)

    n = int(np.sum(~np.isnan(res.maps["gl"].ulps)))
    assert n > 1000
    for key, m in res.maps.items():
        assert m.median <= m.p99 <= m.p999 <= m.worst, key
        assert m.median < 2.0 and m.within_1 > 0.5, key  # most pixels: correctly rounded-ish
        assert 1.0 < m.worst < 1024.0, key  # measured ~232 (GL) / ~125 at 640x480
        assert math.isclose(m.worst, float(np.nanmax(m.ulps)))
    assert res.numpy64_ulps_worst < 1e-3  # float64 is the oracle's arithmetic
    assert res.render_within_1_255 > 0.8 and res.render_diff_median < 1e-3


@pytest.mark.gl
def test_matplotlib_figures(tmp_path, need_module):
    need_module("matplotlib")  # in the test extras
    _, _, paths = figures.make(str(tmp_path), 48, 36, plots=True)
    assert sorted(paths) == ["fresnel", "gl", "numpy32", "renders"]
    for p in paths.values():
        with open(p, "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"


def test_missing_matplotlib_is_a_clear_error(tmp_path, monkeypatch, capsys):
    from hlslc.cli import main

    for name in ("matplotlib", "matplotlib.colors", "matplotlib.figure"):
        monkeypatch.setitem(sys.modules, name, None)  # what `import` sees when it is absent
    assert main(["bench", "figures", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "hlslc: error:" in err and "matplotlib" in err and "hlslc[plots]" in err
    assert not list(tmp_path.rglob("*.png"))
