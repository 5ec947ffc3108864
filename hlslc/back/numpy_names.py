"""Python names for the NumPy writer: the only way HLSL text reaches emitted Python.

Stage: backend (NumPy).  Invariants: every name the writer emits is built here, from an HLSL
identifier that matched `IDENT` (ASCII `[A-Za-z_][A-Za-z0-9_]*`) plus a fixed prefix, so no
HLSL name can be a Python keyword, builtin, dunder or one of the module's own globals
(`rt`, `f_*`, `k*_*`, `z_*`): variables are `v_NAME` (`v2_NAME`, `v3_NAME`... for a second and
later variable of the same name in one function), functions `f_NAME` (`f2_NAME`... for
overloads), constants `k<kind>_<number>`, zero values `z_<n>`, and `b` before any of the last
three for its copy whose lanes are two axes (`bf_NAME`, `bkf_1p0`, `bz_1`: code of a loop run
with its iterations as an array axis); temporaries and masks (`t1`, `m1`, `rv`, `lm1`,
`gb1`, ...) contain no underscore after a letter prefix, so they never collide with a
prefixed name.  Struct fields and global names appear only as string
literals (`repr` of a validated identifier).  Numbers appear only through `number_literal`.
"""

from __future__ import annotations

import keyword
import math
import re

IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")

# Names the emitted module itself binds or reads; nothing derived from HLSL may equal them.
MODULE_GLOBALS = ("rt", "init_globals")


class UnsafeName(Exception):
    """An identifier the writer refuses to emit (the front end should never produce one)."""


def check_ident(name: str) -> str:
    if not isinstance(name, str) or not IDENT.match(name) or not name.isascii():
        raise UnsafeName(f"not an HLSL identifier: {name!r}")
    return name


def var_name(name: str, serial: int) -> str:
    """`v_x` for the first variable called x in a function, `v2_x` for the second, ..."""
    check_ident(name)
    return f"v_{name}" if serial <= 1 else f"v{serial}_{name}"


def func_name(name: str, overload: int) -> str:
    check_ident(name)
    return f"f_{name}" if overload == 0 else f"f{overload + 1}_{name}"


def key_literal(name: str) -> str:
    """A struct field or global name as a Python string literal."""
    return repr(check_ident(name))


def number_literal(value) -> str:
    """A validated Python number as source text (bool/int/float only, exact types)."""
    if type(value) is bool:
        return "True" if value else "False"
    if type(value) is int:
        return repr(value)
    if type(value) is float:
        if math.isnan(value):
            return "rt.NAN"
        if math.isinf(value):
            return "rt.INF" if value > 0 else "(-rt.INF)"
        text = repr(value)
        float(text)  # round-trips by construction; fails loudly if it ever did not
        return text
    raise UnsafeName(f"not a number literal: {value!r}")


def const_name(kind: str, value) -> str:
    """A deterministic, readable module-level name for a literal: kf_0p5, ki_3, kb_true."""
    if type(value) is bool:
        return f"kb_{'true' if value else 'false'}"
    text = number_literal(value)
    if text.startswith("rt.") or text.startswith("(-rt."):
        text = {"rt.NAN": "nan", "rt.INF": "inf", "(-rt.INF)": "minf"}[text]
    text = text.replace("-", "m").replace("+", "").replace(".", "p")
    name = f"k{kind}_{text}"
    if not IDENT.match(name) or keyword.iskeyword(name):
        raise UnsafeName(f"bad constant name {name!r}")
    return name


def batched_name(name: str) -> str:
    """The name of the two-lane-axis copy of a function, constant or zero value (`bf_NAME`)."""
    if not IDENT.match(name) or "_" not in name:
        raise UnsafeName(f"not a generated name: {name!r}")
    return "b" + name
