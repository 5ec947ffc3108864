"""Property tests of the layout engine over generated cbuffers, and Slang as a D3D oracle.

Invariants (d3d): members in declaration order, no overlap, every scalar/vector run aligned to
its component size and inside one register (runs wider than a register start one), arrays /
structs / matrices and every array element start a register, placement is as tight as the rules
allow, sizes are the end of the last component, pack -> unpack round-trips and every padding
byte holds the poison.  std140/std430: base alignment and no overlap.

The oracle: Slang's compiler (inside the `slangpy` wheel) reflects D3D constant-buffer offsets
when asked for HLSL output.  We call its C API through ctypes (the wheel ships no `slangc`
binary), with column_major as the default matrix layout (Slang's own default is row_major).
Slang's `half` is 16-bit, so the oracle comparison leaves half out.
"""

from __future__ import annotations

import ctypes
import glob
import os
import random

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    Array,
    Field,
    Matrix,
    ScalarKind,
    Struct,
    Type,
    array,
    matrix,
    scalar,
    vector,
)
from hlslc.layout import (
    REGISTER,
    TypeLayout,
    buffer_leaves,
    data_mask,
    layout_cbuffer,
    pack_cbuffer,
    unpack_cbuffer,
)
from hlslc.values import zero_value

KINDS = (ScalarKind.BOOL, ScalarKind.INT, ScalarKind.UINT, ScalarKind.FLOAT, ScalarKind.DOUBLE,
         ScalarKind.HALF)


# --- a generator of random cbuffers -----------------------------------------------------------


class Gen:
    """Random cbuffer declarations from a `random.Random`; structs get fresh names."""

    def __init__(self, rng: random.Random, kinds=KINDS, prefix: str = "") -> None:
        self.rng = rng
        self.prefix = prefix
        self.kinds = kinds
        self.structs: list[Struct] = []

    def base(self, depth: int) -> tuple[Type, str | None]:
        r = self.rng
        pick = r.random()
        kind = r.choice(self.kinds)
        if pick < 0.12 and depth < 2:
            n = r.randint(1, 4)
            fields = []
            for i in range(n):
                t, major = self.member_type(depth + 1)
                fields.append(Field(f"f{i}", t, None, major))
            s = Struct(f"{self.prefix}S{len(self.structs)}", tuple(fields))
            self.structs.append(s)
            return s, None
        if pick < 0.35:
            return scalar(kind), None
        if pick < 0.7:
            return vector(kind, r.randint(1, 4)), None
        major = r.choice(("row", "column"))
        return matrix(kind, r.randint(1, 4), r.randint(1, 4)), major

    def member_type(self, depth: int = 0) -> tuple[Type, str | None]:
        t, major = self.base(depth)
        dims = [self.rng.randint(1, 3) for _ in range(self.rng.choice((0, 0, 0, 1, 1, 2)))]
        for n in reversed(dims):
            t = array(t, n)
        return t, major

    def cbuffer(self, name: str = "CB", count: int | None = None) -> ir.CBuffer:
        n = count if count is not None else self.rng.randint(1, 8)
        members = []
        for i in range(n):
            t, major = self.member_type()
            members.append(ir.Var(f"m{i}", t, ir.VarKind.UNIFORM, True, major, None, name))
        return ir.CBuffer(name, None, tuple(members))


def hlsl_decl(name: str, t: Type, major: str | None, typedefs: dict[str, str]) -> str:
    """One declaration.  An array of matrices with a major goes through a typedef: Slang
    (2026.12) ignores `row_major` written on an array of matrices (FXC honours it, see the
    [FXC] listing in test_layout.py), but honours it on a typedef'd element type."""
    dims = ""
    while isinstance(t, Array):
        dims += f"[{t.length}]"
        t = t.element
    if not isinstance(t, Matrix) or major is None:
        return f"{t.hlsl} {name}{dims};"
    spelled = f"{major}_major {t.hlsl}"
    if not dims:
        return f"{spelled} {name};"
    alias = typedefs.setdefault(spelled, f"M_{major}_{t.hlsl}")
    return f"{alias} {name}{dims};"


def hlsl_source(batch) -> str:
    """HLSL for [(gen, cbuffer)]: each generator's structs (callees first), then the cbuffer."""
    typedefs: dict[str, str] = {}
    lines = []
    for gen, cb in batch:
        for s in gen.structs:
            body = " ".join(hlsl_decl(f.name, f.type, f.major, typedefs) for f in s.fields)
            lines.append(f"struct {s.name} {{ {body} }};")
        members = " ".join(hlsl_decl(v.name, v.type, v.major, typedefs) for v in cb.members)
        lines.append(f"cbuffer {cb.name} {{ {members} }};")
    heads = [f"typedef {spelled} {alias};" for spelled, alias in typedefs.items()]
    return "\n".join(heads + lines) + "\n"


# --- invariants --------------------------------------------------------------------------------


def _round_up(n, m):
    return (n + m - 1) // m * m


def check_tree(fl: TypeLayout, off: int) -> None:
    """Register starts for arrays, structs, matrices and array elements, recursively."""
    t = fl.type
    if isinstance(t, (Array, Struct, Matrix)):
        assert off % REGISTER == 0, (t, off)
    if isinstance(t, Array):
        assert fl.array_stride == _round_up(fl.element.size, REGISTER)
        assert fl.size == (t.length - 1) * fl.array_stride + fl.element.size
        for i in range(t.length):
            check_tree(fl.element, off + i * fl.array_stride)
    if isinstance(t, Struct):
        end = 0
        for f in fl.fields:
            assert f.offset >= end
            check_member_place(end, f.offset, f.layout)
            check_tree(f.layout, off + f.offset)
            end = f.offset + f.layout.size
        assert fl.size == end
    if isinstance(t, Matrix):
        count = t.cols if fl.major == "column" else t.rows
        comps = t.rows if fl.major == "column" else t.cols
        csize = 8 if t.scalar.kind is ScalarKind.DOUBLE else 4
        assert fl.size == (count - 1) * fl.matrix_stride + comps * csize


def check_member_place(prev_end: int, off: int, fl: TypeLayout) -> None:
    """The placement is legal and as tight as the d3d rules allow."""
    if fl.starts_register:
        assert off == _round_up(prev_end, REGISTER)
        return
    cand = _round_up(prev_end, fl.align)
    if cand % REGISTER + fl.size <= REGISTER:
        assert off == cand
    else:
        assert off == _round_up(cand, REGISTER)


def check_d3d(cb: ir.CBuffer) -> None:
    lay = layout_cbuffer(cb)
    end = 0
    for m in lay.members:
        check_member_place(end, m.offset, m.layout)
        check_tree(m.layout, m.offset)
        end = m.offset + m.layout.size
    assert lay.size == end and lay.padded_size == _round_up(end, REGISTER)
    runs = sorted(buffer_leaves(lay), key=lambda leaf: leaf.offset)
    for leaf in runs:
        csize = 8 if leaf.kind is ScalarKind.DOUBLE else 4
        assert leaf.offset % csize == 0
        if leaf.size <= REGISTER:
            assert leaf.offset // REGISTER == (leaf.offset + leaf.size - 1) // REGISTER, leaf
        else:
            assert leaf.offset % REGISTER == 0, leaf
    for a, b in zip(runs, runs[1:], strict=False):
        assert a.offset + a.size <= b.offset, (a, b)  # no overlap
    if runs:
        assert max(leaf.offset + leaf.size for leaf in runs) == lay.size


def check_gl(cb: ir.CBuffer, rules: str) -> None:
    lay = layout_cbuffer(cb, rules)
    end = 0
    for m in lay.members:
        assert m.offset % m.layout.align == 0 and m.offset >= end
        end = m.offset + m.layout.size
    runs = sorted(buffer_leaves(lay), key=lambda leaf: leaf.offset)
    for a, b in zip(runs, runs[1:], strict=False):
        assert a.offset + a.size <= b.offset, (a, b)


def random_value(t: Type, rng: np.random.Generator):
    z = zero_value(t)
    return _fill(z, t, rng)


def _fill(z, t: Type, rng):
    if isinstance(z, dict):
        base = t
        while isinstance(base, Array):
            base = base.element
        return {f.name: _fill(z[f.name], f.type, rng) for f in base.fields}
    if isinstance(z, list):
        return [_fill(e, t.element, rng) for e in z]
    if z.dtype == np.bool_:
        return rng.integers(0, 2, z.shape).astype(bool)
    if z.dtype.kind in "iu":
        info = np.iinfo(z.dtype)
        return rng.integers(info.min, info.max, z.shape, dtype=z.dtype, endpoint=True)
    return (rng.standard_normal(z.shape) * 1e3).astype(z.dtype)


def assert_same(a, b, path=""):
    if isinstance(a, dict):
        assert list(a) == list(b), path
        for k in a:
            assert_same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_same(x, y, f"{path}[{i}]")
    else:
        assert a.dtype == b.dtype and a.shape == b.shape, path
        assert np.array_equal(a, b), path


@settings(max_examples=500)
@given(st.randoms(use_true_random=False))
def test_d3d_invariants_and_round_trip(r):
    cb = Gen(r).cbuffer()
    check_d3d(cb)
    check_gl(cb, "std140")
    check_gl(cb, "std430")
    lay = layout_cbuffer(cb)
    rng = np.random.default_rng(r.getrandbits(32))
    values = {v.name: random_value(v.type, rng) for v in cb.members}
    data = pack_cbuffer(lay, values, poison=0xA5)
    assert len(data) == lay.padded_size
    back = unpack_cbuffer(lay, data)
    assert_same({k: values[k] for k in back}, back)
    raw = np.frombuffer(data, np.uint8)
    assert np.all(raw[~data_mask(lay)] == 0xA5)  # every padding byte is poison


# --- Slang, an independent implementation of the D3D rules ----------------------------------


class Slang:
    """Just enough of Slang's C API to reflect cbuffer offsets for the HLSL target."""

    SLANG_HLSL = 5
    SOURCE_HLSL = 2
    UNIFORM = 8
    COLUMN_MAJOR = 2

    def __init__(self) -> None:
        import slangpy

        libs = glob.glob(os.path.join(os.path.dirname(slangpy.__file__), "libslang-compiler.so*"))
        lib = ctypes.CDLL(libs[0])
        P, I, S = ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p
        U, Z = ctypes.c_uint, ctypes.c_size_t
        for name, res, args in [
            ("spCreateSession", P, [S]), ("spCreateCompileRequest", P, [P]),
            ("spDestroyCompileRequest", None, [P]), ("spSetCodeGenTarget", None, [P, I]),
            ("spSetMatrixLayoutMode", None, [P, I]),
            ("spAddTranslationUnit", I, [P, I, S]),
            ("spAddTranslationUnitSourceString", None, [P, I, S, S]),
            ("spCompile", I, [P]), ("spGetDiagnosticOutput", S, [P]),
            ("spGetReflection", P, [P]), ("spReflection_GetParameterCount", U, [P]),
            ("spReflection_GetParameterByIndex", P, [P, U]),
            ("spReflectionVariableLayout_GetTypeLayout", P, [P]),
            ("spReflectionVariableLayout_GetVariable", P, [P]),
            ("spReflectionVariable_GetName", S, [P]),
            ("spReflectionVariableLayout_GetOffset", Z, [P, I]),
            ("spReflectionTypeLayout_GetSize", Z, [P, I]),
            ("spReflectionTypeLayout_GetElementTypeLayout", P, [P]),
            ("spReflectionTypeLayout_GetElementStride", Z, [P, I]),
            ("spReflectionTypeLayout_GetFieldCount", U, [P]),
            ("spReflectionTypeLayout_GetFieldByIndex", P, [P, U]),
            ("spReflectionTypeLayout_getKind", I, [P]),
        ]:
            fn = getattr(lib, name)
            fn.restype, fn.argtypes = res, args
        self.lib = lib
        self.session = lib.spCreateSession(None)

    def reflect(self, source: str) -> dict[str, list]:
        """cbuffer name -> [(member, offset, size, nested)] with nested the same for structs
        (and struct array elements)."""
        lib = self.lib
        req = lib.spCreateCompileRequest(self.session)
        try:
            lib.spSetCodeGenTarget(req, self.SLANG_HLSL)
            lib.spSetMatrixLayoutMode(req, self.COLUMN_MAJOR)
            tu = lib.spAddTranslationUnit(req, self.SOURCE_HLSL, None)
            lib.spAddTranslationUnitSourceString(req, tu, b"gen.hlsl", source.encode())
            if lib.spCompile(req) != 0:
                raise AssertionError(lib.spGetDiagnosticOutput(req).decode() + source)
            refl = lib.spGetReflection(req)
            out = {}
            for i in range(lib.spReflection_GetParameterCount(refl)):
                vl = lib.spReflection_GetParameterByIndex(refl, i)
                name = self._name(vl)
                elem = lib.spReflectionTypeLayout_GetElementTypeLayout(
                    lib.spReflectionVariableLayout_GetTypeLayout(vl))
                out[name] = self._fields(elem)
            return out
        finally:
            lib.spDestroyCompileRequest(req)

    def _name(self, vl) -> str:
        return self.lib.spReflectionVariable_GetName(
            self.lib.spReflectionVariableLayout_GetVariable(vl)).decode()

    def _fields(self, tl) -> list:
        lib = self.lib
        out = []
        for j in range(lib.spReflectionTypeLayout_GetFieldCount(tl)):
            f = lib.spReflectionTypeLayout_GetFieldByIndex(tl, j)
            ft = lib.spReflectionVariableLayout_GetTypeLayout(f)
            inner = ft
            strides = []
            while lib.spReflectionTypeLayout_getKind(inner) == 2:  # array
                strides.append(lib.spReflectionTypeLayout_GetElementStride(inner, self.UNIFORM))
                inner = lib.spReflectionTypeLayout_GetElementTypeLayout(inner)
            nested = self._fields(inner) if lib.spReflectionTypeLayout_getKind(inner) == 1 else []
            out.append((self._name(f), lib.spReflectionVariableLayout_GetOffset(f, self.UNIFORM),
                        lib.spReflectionTypeLayout_GetSize(ft, self.UNIFORM), strides, nested))
        return out


def ours(fields) -> list:
    out = []
    for f in fields:
        fl = f.layout
        strides = []
        while isinstance(fl.type, Array):
            strides.append(fl.array_stride)
            fl = fl.element
        nested = ours(fl.fields) if isinstance(fl.type, Struct) else []
        out.append((f.name, f.offset, f.layout.size, strides, nested))
    return out


@pytest.fixture(scope="module")
def slang(need_module):
    need_module("slangpy")  # the Slang oracle, in the test extras
    return Slang()


def test_slang_oracle_known_case(slang):
    # The DXC issue #1202 case: Slang must put c at 52 like FXC, or the oracle is not one.
    got = slang.reflect("cbuffer CB { float3 a; int b[3]; float3 c; };")
    assert [(n, o, s) for n, o, s, _, _ in got["CB"]] == [("a", 0, 12), ("b", 16, 36),
                                                           ("c", 52, 12)]


def test_slang_oracle_agrees_on_generated_cbuffers(slang):
    rng = random.Random(20261213)
    kinds = tuple(k for k in KINDS if k is not ScalarKind.HALF)  # Slang's half is 16-bit
    batch = []
    for i in range(300):
        gen = Gen(rng, kinds, prefix=f"T{i}_")
        batch.append((gen, gen.cbuffer(f"CB{i}")))
    got = slang.reflect(hlsl_source(batch))
    mismatches = []
    for gen, cb in batch:
        mine = ours(layout_cbuffer(cb).members)
        theirs = got[cb.name]
        if mine != theirs:
            mismatches.append((cb.name, hlsl_source([(gen, cb)]), mine, theirs))
    assert not mismatches, mismatches[:3]
