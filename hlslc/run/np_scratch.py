"""Which arrays the NumPy runtime may overwrite: reference counts, shapes, in-place operators.

Stage: runtime (NumPy execution), a part of `hlslc.run.np_rt`.  Values are never changed in
place once a variable, struct, memo entry or other array can see them (np_rt's invariant), so
a runtime function may write its result into an operand only when that operand is a temporary
nobody else holds: an expression's fresh result, or a local that emitted code moved out of its
name at its last use (`hlslc.back.numpy_live`).  CPython's reference count tells them apart
exactly, because emitted code keeps no reference it does not name; `_TEMP_REFS` is probed once
(0 where a bound variable would look the same: then nothing is ever taken for scratch).

Invariants: an in-place form runs the same ufunc loop on the same operands as the expression
it replaces (same dtype, the result's shape), so it gives the same bits; anything it cannot
prove (a view, a read-only or non-contiguous array, mixed dtypes, a list) takes the plain path.
"""

from __future__ import annotations

import sys

import numpy as np


def _probe_refs() -> int:
    """The reference count a method sees for an argument that is a temporary of its caller
    (CPython 3.11: the callee's local and getrefcount's own argument), or 0 when a bound
    variable would look the same -- then nothing is ever taken for scratch."""
    class _P:
        def m(self, a):
            return sys.getrefcount(a)

    p = _P()
    temp = p.m(np.empty(1))
    held = np.empty(1)
    return temp if p.m(held) > temp else 0


_TEMP_REFS = _probe_refs()


def _scratch(refs: int, a) -> bool:
    """Whether `a`, seen with `refs` references by the `rt` function it was passed to, is a
    temporary array only that call holds: an expression's fresh result or a moved local
    (hlslc.back.numpy_live), which no variable, struct, memo or other array can see, so the
    call may overwrite it.  Emitted code keeps no reference it does not name, so the count is
    exact.  Call it as `_scratch(sys.getrefcount(a), a)`: the count is taken before `a` is
    pushed again as an argument (`_scratch(a, sys.getrefcount(a))` counts one more)."""
    return refs == _TEMP_REFS and type(a) is np.ndarray and a.base is None and \
        a.flags.writeable and a.flags.c_contiguous


def _fits(a: np.ndarray, b) -> bool:
    """Whether a ufunc of (a, b) can write its result into `a`: same dtype, and b broadcasts
    to a's shape (a plain shape test: np.broadcast_shapes costs microseconds per call)."""
    b = np.asarray(b) if not isinstance(b, np.ndarray) else b
    sa, sb = a.shape, b.shape
    if a.dtype != b.dtype or len(sb) > len(sa):
        return False
    tail = sa[len(sa) - len(sb):]
    return sa == sb or all(y == x or y == 1 for x, y in zip(tail, sb, strict=True))


def _fresh(a) -> bool:
    """Whether `a` is an array this module made and owns (so it may be overwritten)."""
    return isinstance(a, np.ndarray) and a.base is None and a.flags.writeable and a.ndim > 0


def _binary_op(op, uf):
    """`a op b` of emitted code (op the operator, uf the ufunc it calls on arrays); for two
    arrays of one dtype, written into an operand that is a temporary nobody else holds
    (`_scratch`, by the reference count this function sees) and already has the result's
    shape: the same ufunc loop, so the same bits.  Lists, mixed dtypes: the operator."""
    def f(a, b):
        if type(a) is np.ndarray and type(b) is np.ndarray and a.dtype == b.dtype:
            if _scratch(sys.getrefcount(a), a) and _fits(a, b):
                return uf(a, b, out=a)
            if _scratch(sys.getrefcount(b), b) and _fits(b, a):
                return uf(a, b, out=b)
        return op(a, b)
    return f
