"""Raw, typed and multisample resources through the runtimes: ByteAddressBuffer
Load/Load2/3/4 and GetDimensions, Buffer<T> (NumPy, and GL through a buffer texture), and
Texture2DMS[Array].Load (NumPy; GL eval refuses it clearly).

RW buffers (RWStructuredBuffer, RWBuffer, RWByteAddressBuffer) are written on NumPy into the
evaluator's own copy and handed back as outputs named like the buffer; several lanes storing
to one element in one store keep the highest lane's value (D3D leaves the race undefined).

Expected values are worked out by hand from the D3D11.3 rules: a raw buffer is little-endian
32-bit words and Load ignores an address's low 2 bits (ld_raw needs 4-byte alignment); reads
past the end of a raw or typed buffer, and Load of a sample index or texel outside the
resource, return 0 (22.4.9 ld_raw, 22.4.7 ld2dms).  GL is compared only in range, where GL
defines the result.
"""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np
import pytest

from hlslc.compiler import compile_source
from hlslc.run.np import load_function
from hlslc.run.np_texture import MultisampleTexture
from hlslc.texture.texture import Texture

RAW = """
ByteAddressBuffer gRaw : register(t0);
uint One(uint a) { return gRaw.Load(a); }
uint2 Two(uint a) { return gRaw.Load2(a); }
uint3 Three(uint a) { return gRaw.Load3(a); }
uint4 Four(uint a) { return gRaw.Load4(a); }
uint Bytes(uint a) { uint n; gRaw.GetDimensions(n); return n + 0 * a; }
"""

TYPED = """
Buffer<float4> gF : register(t0);
Buffer<int2> gI : register(t1);
Buffer<uint> gU : register(t2);
float4 F(int i) { return gF[i] + gF.Load(i + 1); }
int2 I(int i) { return gI[i]; }
uint U(int i) { uint n; gU.GetDimensions(n); return gU[i] * 100u + n; }
"""

MS = """
Texture2DMS<float4> gMS : register(t0);
Texture2DMSArray<float2> gMSA : register(t1);
float4 Fetch(int2 p, int s) { return gMS.Load(p, s); }
float4 FetchOff(int2 p, int s) { return gMS.Load(p, s, int2(1, 0)); }
float2 FetchA(int3 p, int s) { return gMSA.Load(p, s); }
uint4 Dims(int k)
{
    uint w, h, n, a, b, c, d;
    gMS.GetDimensions(w, h, n);
    gMSA.GetDimensions(a, b, c, d);
    return uint4(w, h, n, c * 10 + d) + uint(k) * 0u;
}
"""

# 5 words from bytes: word k = bytes 4k..4k+3, little-endian
BYTES = np.array([1, 2, 3, 4, 0x10, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF, 7, 0, 0, 0x80, 9, 0, 0, 0],
                 np.uint8)
WORDS = [0x04030201, 0x10, 0xFFFFFFFF, 0x80000007, 9]


def _run(src, fn, inputs, resources, backend="numpy"):
    m = compile_source(src, "t.hlsl").module
    if backend == "gl":
        from hlslc.run.gl import load_function as load_gl

        return load_gl(m, fn)(inputs, resources=resources)["return"]
    return load_function(m, fn)(inputs, resources=resources)["return"]


def test_byte_address_loads_hand_computed():
    addr = np.array([0, 4, 7, 12, 16, 18, 20, 1 << 20], np.uint32)  # 7 -> word 1, 18 -> 4
    res = {"gRaw": BYTES}
    one = _run(RAW, "One", {"a": addr}, res)
    assert one.tolist() == [WORDS[0], WORDS[1], WORDS[1], WORDS[3], WORDS[4], WORDS[4], 0, 0]
    four = _run(RAW, "Four", {"a": np.array([0, 8], np.uint32)}, res)
    assert four.tolist() == [WORDS[0:4], [WORDS[2], WORDS[3], WORDS[4], 0]]  # past the end: 0
    assert _run(RAW, "Two", {"a": np.array([12], np.uint32)}, res).tolist() == [WORDS[3:5]]
    assert _run(RAW, "Three", {"a": np.array([4], np.uint32)}, res).tolist() == [WORDS[1:4]]
    assert _run(RAW, "Bytes", {"a": np.array([0], np.uint32)}, res).tolist() == [20]
    # any numeric array gives its bytes: uint32 words, or float32 bit patterns
    f = np.array([1.0, -2.0], np.float32)
    got = _run(RAW, "Two", {"a": np.array([0], np.uint32)}, {"gRaw": f})
    assert got.tolist() == [[0x3F800000, 0xC0000000]]


def test_byte_address_errors():
    with pytest.raises(ValueError, match="6 bytes is not a whole number of 32-bit words"):
        _run(RAW, "One", {"a": np.array([0], np.uint32)}, {"gRaw": np.zeros(6, np.uint8)})
    with pytest.raises(ValueError, match="'gRaw' .* is not bound"):
        _run(RAW, "One", {"a": np.array([0], np.uint32)}, {})


def test_typed_buffers_hand_computed():
    fv = np.arange(12, dtype=np.float32).reshape(3, 4)
    res = {"gF": fv, "gI": np.array([[-1, 2], [3, -4]], np.int32),
           "gU": np.array([5, 6, 7], np.uint32)}
    got = _run(TYPED, "F", {"i": np.array([0, 1, 2], np.int32)}, res)
    assert got.tolist() == [(fv[0] + fv[1]).tolist(), (fv[1] + fv[2]).tolist(), fv[2].tolist()]
    assert _run(TYPED, "I", {"i": np.array([1, 0, 2], np.int32)}, res).tolist() == \
        [[3, -4], [-1, 2], [0, 0]]
    assert _run(TYPED, "U", {"i": np.array([2, 3], np.int32)}, res).tolist() == [703, 3]


@pytest.mark.gl
def test_typed_and_raw_buffers_on_gl(gl_context):
    fv = np.linspace(-3, 5, 16, dtype=np.float32).reshape(4, 4)
    res = {"gF": fv, "gI": np.array([[-1, 2], [3, -4]], np.int32),
           "gU": np.array([5, 6, 7], np.uint32)}
    i = np.array([0, 1, 2], np.int32)
    for fn in ("F", "I", "U"):
        want = _run(TYPED, fn, {"i": i if fn != "I" else i[:2]}, res)
        got = _run(TYPED, fn, {"i": i if fn != "I" else i[:2]}, res, backend="gl")
        assert np.array_equal(got, want), fn  # exact: no arithmetic beyond float32 adds
    addr = np.array([0, 4, 7, 16], np.uint32)
    for fn in ("One", "Two", "Bytes"):
        a = addr if fn != "Two" else addr[:3]
        want = _run(RAW, fn, {"a": a}, {"gRaw": BYTES})
        got = _run(RAW, fn, {"a": a}, {"gRaw": BYTES}, backend="gl")
        assert np.array_equal(got, want), fn
    assert _run(RAW, "Four", {"a": np.array([0], np.uint32)}, {"gRaw": BYTES},
                backend="gl").tolist() == [WORDS[0:4]]


def _ms():
    """4 samples of a 4x2 RGBA float texture: sample k, texel (x, y) = 100 k + 4 (4 y + x) + c;
    2 samples of a 3-slice 4x2 RG array: 100 k + 2 (8 slice + 4 y + x) + c."""
    fmt = "R32G32B32A32_FLOAT"
    s = [Texture.from_levels("2d", fmt, [np.arange(32, dtype=np.float32).reshape(2, 4, 4)
                                         + 100 * k]) for k in range(4)]
    sa = [Texture.from_levels("2d", "R32G32_FLOAT",
                              [np.arange(48, dtype=np.float32).reshape(3, 2, 4, 2) + 100 * k],
                              array=True) for k in range(2)]
    return {"gMS": MultisampleTexture(tuple(s)), "gMSA": sa}


def test_multisample_load_hand_computed():
    res = _ms()
    p = np.array([[0, 0], [3, 1], [1, 1], [4, 0], [1, 0]], np.int32)
    s = np.array([0, 3, 2, 1, -1], np.int32)
    got = _run(MS, "Fetch", {"p": p, "s": s}, res)
    assert got.tolist() == [[0, 1, 2, 3], [328, 329, 330, 331], [220, 221, 222, 223],
                            [0, 0, 0, 0], [0, 0, 0, 0]]  # x = 4 and sample -1: outside -> 0
    got = _run(MS, "FetchOff", {"p": p[:3], "s": s[:3]}, res)
    assert got.tolist() == [[4, 5, 6, 7], [0, 0, 0, 0], [224, 225, 226, 227]]
    p3 = np.array([[0, 0, 0], [3, 1, 2], [1, 1, 5]], np.int32)
    got = _run(MS, "FetchA", {"p": p3, "s": np.array([0, 1, 1], np.int32)}, res)
    assert got.tolist() == [[0, 1], [146, 147], [0, 0]]  # slice 5 of 3: outside -> 0
    assert _run(MS, "Dims", {"k": np.zeros(1, np.int32)}, res).tolist() == [[4, 2, 4, 32]]


def test_multisample_from_npz_and_errors(tmp_path):
    (tmp_path / "t.hlsl").write_text(MS)
    d = {f"gMS.sample{k}": np.full((2, 4, 4), k, np.float32) for k in range(2)}
    d["gMSA.sample0"] = np.zeros((3, 2, 4, 2), np.float32)
    np.savez(tmp_path / "in.npz", p=np.array([[1, 1]], np.int32), s=np.array([1], np.int32),
             **d)

    def hlslc(*args):
        return subprocess.run([sys.executable, "-m", "hlslc", "eval", "t.hlsl", *args],
                              cwd=tmp_path, capture_output=True, text=True, timeout=120)

    r = hlslc("-F", "Fetch", "--inputs", "in.npz", "-o", "o.npz")
    assert r.returncode == 0, r.stderr
    assert np.load(tmp_path / "o.npz")["return"].tolist() == [[1, 1, 1, 1]]
    r = hlslc("-F", "Fetch", "--inputs", "in.npz", "-o", "g.npz", "--backend", "gl")
    assert r.returncode == 1
    assert "GL eval does not bind multisample textures" in r.stderr
    np.savez(tmp_path / "bad.npz", p=np.array([[1, 1]], np.int32), s=np.array([1], np.int32),
             **{"gMS.mip0": np.zeros((2, 4, 4), np.float32)})
    r = hlslc("-F", "Fetch", "--inputs", "bad.npz", "-o", "b.npz")
    assert r.returncode == 1 and "give its samples as 'gMS.sample0'" in r.stderr



RW = """
struct P { float3 pos; uint id; };
RWStructuredBuffer<float4> gOut : register(u0);
RWStructuredBuffer<P> gP : register(u1);
RWByteAddressBuffer gRaw : register(u2);
RWBuffer<uint> gTyped : register(u3);
RWTexture2D<float4> gImg : register(u4);
float4 W(int i, float4 v) { gOut[i] = v * 2; return v; }
float4 Masked(int i, float4 v) { if (v.x > 5) gOut[i] = v; return v; }
float4 ReadBack(int i, float4 v) { gOut[0] = v; return gOut[0]; }
void Put() { gOut[3] = float4(1, 2, 3, 4); }
float4 Call(float4 v) { if (v.x > 100) Put(); return v; }
uint Member(int i, uint id) { gP[i].id = id; gP[i].pos = float3(id, 0, 1); return gP[i].id; }
uint Raw(uint a, uint v) { gRaw.Store2(a, uint2(v, v + 1)); return gRaw.Load(a); }
uint Typed(int i, uint v) { gTyped[i] = v + 1; return gTyped[i]; }
float4 T(int2 p, float4 v) { gImg[p] = v; return v; }
"""

V = np.arange(16, dtype=np.float32).reshape(4, 4)


def _rw(fn, inputs, res, backend="numpy"):
    m = compile_source(RW, "t.hlsl").module
    if backend == "gl":
        from hlslc.run.gl import load_function as load_gl

        return load_gl(m, fn)(inputs, resources=res)
    return load_function(m, fn)(inputs, resources=res)


def test_rw_structured_whole_elements_last_lane_wins():
    # lanes 1 and 2 both store to element 2: the highest lane's value is kept (the NumPy
    # backend's rule; D3D leaves it undefined); index 7 is outside: dropped (D3D)
    given = np.full((4, 4), -1, np.float32)
    out = _rw("W", {"i": np.array([0, 2, 2, 7], np.int32), "v": V}, {"gOut": given})
    want = np.full((4, 4), -1, np.float32)
    want[0], want[2] = 2 * V[0], 2 * V[2]
    assert np.array_equal(out["gOut"], want)
    assert np.array_equal(given, np.full((4, 4), -1, np.float32))  # the caller's array intact


def test_rw_stores_only_from_active_lanes_and_reads_see_them():
    out = _rw("Masked", {"i": np.array([0, 1, 2, 3], np.int32), "v": V},
              {"gOut": np.zeros((4, 4), np.float32)})
    want = np.zeros((4, 4), np.float32)
    want[2:] = V[2:]  # v.x = 0, 4, 8, 12: lanes 2 and 3 store
    assert np.array_equal(out["gOut"], want)
    # all lanes store element 0 in lockstep, then read it: the highest lane's value, for all
    out = _rw("ReadBack", {"i": np.zeros(4, np.int32), "v": V},
              {"gOut": np.zeros((4, 4), np.float32)})
    assert np.array_equal(out["return"], np.broadcast_to(V[3], (4, 4)))
    # a call with no per-lane argument still runs under the caller's mask: no lane active
    out = _rw("Call", {"v": V}, {"gOut": np.zeros((4, 4), np.float32)})
    assert not out["gOut"].any()
    v = V.copy()
    v[1, 0] = 200
    out = _rw("Call", {"v": v}, {"gOut": np.zeros((4, 4), np.float32)})
    assert out["gOut"][3].tolist() == [1, 2, 3, 4] and not out["gOut"][:3].any()


def test_rw_struct_members_raw_and_typed():
    rec = np.zeros(3, [("pos", np.float32, (3,)), ("id", np.uint32)])
    out = _rw("Member", {"i": np.array([2, 0], np.int32), "id": np.array([7, 9], np.uint32)},
              {"gP": rec})
    assert out["return"].tolist() == [7, 9]
    assert out["gP"]["id"].tolist() == [9, 0, 7]
    assert out["gP"]["pos"].tolist() == [[9, 0, 1], [0, 0, 0], [7, 0, 1]]
    out = _rw("Raw", {"a": np.array([0, 9], np.uint32), "v": np.array([5, 50], np.uint32)},
              {"gRaw": np.zeros(4, np.uint32)})
    # byte address 9 is word 2 (low bits ignored): words 2, 3 = 50, 51; words 0, 1 = 5, 6
    assert out["gRaw"].tolist() == [5, 6, 50, 51] and out["return"].tolist() == [5, 50]
    out = _rw("Typed", {"i": np.array([1, 5], np.int32), "v": np.array([10, 20], np.uint32)},
              {"gTyped": np.zeros(3, np.uint32)})
    assert out["gTyped"].tolist() == [0, 11, 0] and out["return"].tolist() == [11, 0]


def test_rw_texture_stores_are_a_clear_error():
    with pytest.raises(ValueError, match=re.escape("stores into RW textures")):
        _rw("T", {"p": np.zeros((1, 2), np.int32), "v": V[:1]}, {})


@pytest.mark.gl
def test_rw_on_gl_is_a_clear_error(gl_context):
    with pytest.raises(ValueError, match=re.escape(
            "'gOut' (RWStructuredBuffer<float4>): GL eval does not bind RW textures or "
            "buffers yet")):
        _rw("W", {"i": np.zeros(1, np.int32), "v": V[:1]},
            {"gOut": np.zeros((4, 4), np.float32)}, "gl")


def test_eval_hands_rw_buffers_back_in_the_output_npz(tmp_path):
    (tmp_path / "t.hlsl").write_text(RW)
    np.savez(tmp_path / "in.npz", i=np.array([3, 1], np.int32), v=V[:2],
             gOut=np.zeros((4, 4), np.float32))
    r = subprocess.run([sys.executable, "-m", "hlslc", "eval", "t.hlsl", "-F", "W", "--inputs",
                        "in.npz", "-o", "out.npz"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    got = np.load(tmp_path / "out.npz")
    assert sorted(got.files) == ["gOut", "return"]
    assert got["gOut"].tolist() == [[0] * 4, (2 * V[1]).tolist(), [0] * 4, (2 * V[0]).tolist()]
