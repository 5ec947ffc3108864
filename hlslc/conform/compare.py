"""Comparison rules: how an executor's output leaf is judged against its expectation.

Stage: conformance (judging).  A rule is text from a case header, parsed once:

    exact        equal values (NaN equals NaN, +0 equals -0)
    bits         identical bit patterns in the executor's dtype (tells -0 from +0, NaN payloads)
    ulp N        at most N units in the last place of the executor's dtype
    abs X        |got - want| <= X
    rel X        |got - want| <= X * |want|
    A or B       either rule passes (e.g. 'ulp 3 or abs 1e-7' for results near zero)

Expected values (float64 from an oracle, or literals) are first rounded to the executor's
dtype, so `exact` means "the correctly rounded result".  For every rule, NaN matches only NaN
and an infinity only the same infinity.  Integers and bools compare exactly whatever the rule.

Invariant: `judge` is pure and vectorized over lanes; it returns per-leaf numbers (worst ULP,
worst ratio of error to tolerance, the first failing lanes) that the reports sort by.
"""

from __future__ import annotations

import numpy as np

from hlslc.record import Record


class RuleError(ValueError):
    """A rule string that does not parse."""


class Rule(Record):
    """One parsed rule: alternatives, each (kind, bound)."""

    text: str
    alternatives: tuple[tuple[str, float], ...]


_KINDS = {"exact": False, "bits": False, "ulp": True, "abs": True, "rel": True}


def parse_rule(text: object) -> Rule:
    if not isinstance(text, str) or not text.strip():
        raise RuleError("a rule is a string: 'exact', 'bits', 'ulp N', 'abs X', 'rel X', or "
                        "alternatives joined by 'or'")
    alts = []
    for part in text.split(" or "):
        words = part.split()
        if not words or words[0] not in _KINDS:
            raise RuleError(f"unknown rule '{part.strip()}' (known: exact, bits, ulp N, abs X, "
                            "rel X)")
        needs = _KINDS[words[0]]
        if len(words) != (2 if needs else 1):
            raise RuleError(f"rule '{part.strip()}': '{words[0]}' "
                            f"{'takes one number' if needs else 'takes no number'}")
        bound = 0.0
        if needs:
            try:
                bound = float(words[1])
            except ValueError:
                raise RuleError(f"rule '{part.strip()}': '{words[1]}' is not a number") from None
            if not bound >= 0:
                raise RuleError(f"rule '{part.strip()}': the bound must be >= 0")
        alts.append((words[0], bound))
    return Rule(text.strip(), tuple(alts))


EXACT = parse_rule("exact")

_UINT = {2: np.uint16, 4: np.uint32, 8: np.uint64}
_INT = {2: np.int16, 4: np.int32, 8: np.int64}


def ordered(a: np.ndarray) -> np.ndarray:
    """Float bits mapped to integers in the float order, -0 and +0 both to 0 (the same value:
    the distance from the smallest negative to the smallest positive subnormal is 2)."""
    size = a.dtype.itemsize
    bits = a.view(_INT[size]).astype(np.int64)
    top = np.int64(1) << (size * 8 - 1)
    return np.where(bits < 0, -(bits + top), bits)


def ulp_distance(got: np.ndarray, want: np.ndarray) -> np.ndarray:
    """Per-element ULP distance in got's dtype (inf where NaN-ness or infinities differ)."""
    g = np.asarray(got)
    w = np.asarray(want).astype(g.dtype)
    # Subtract as integers: float64's ordered bits are ~2^62, which as float64 round to
    # multiples of 1024, so differences under 512 ULP would read as 0.  uint64 arithmetic
    # gives |a - b| exactly (it is below 2^64).
    og, ow = ordered(g), ordered(w)
    u = np.uint64
    d = np.where(og >= ow, og.view(u) - ow.view(u), ow.view(u) - og.view(u)).astype(np.float64)
    gn, wn = np.isnan(g), np.isnan(w)
    d = np.where(gn | wn, np.where(gn & wn, 0.0, np.inf), d)
    return d


class LeafVerdict(Record):
    """The judgement of one output leaf on one executor."""

    output: str
    rule: str
    source: str
    passed: bool
    compared: int  # lanes compared (lanes the expectation leaves undefined are not)
    failed: int  # lanes failing
    worst_ulp: float  # nan for integer/bool leaves
    worst_ratio: float  # worst error / tolerance over the rule's first alternative (<= 1 passes)
    first_bad: tuple[int, ...]  # up to 5 failing lane indices


def _special_ok(g: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(is special, special matches): NaN only NaN, inf only the same inf."""
    special = ~np.isfinite(g) | ~np.isfinite(w)
    same = (np.isnan(g) & np.isnan(w)) | (g == w)
    return special, same


def _alternative(kind: str, bound: float, g: np.ndarray, w: np.ndarray):
    """(ok per element, error/tolerance ratio per element)."""
    if kind == "bits":
        ok = g.view(_UINT[g.dtype.itemsize]) == w.view(_UINT[g.dtype.itemsize])
        return ok, np.where(ok, 0.0, np.inf)
    special, same = _special_ok(g, w)
    with np.errstate(all="ignore"):
        if kind == "exact":
            ok = same
            ratio = np.where(ok, 0.0, np.inf)
        elif kind == "ulp":
            d = ulp_distance(g, w)
            ok = d <= bound
            ratio = d / bound if bound else np.where(d == 0, 0.0, np.inf)
        else:
            err = np.abs(g.astype(np.float64) - w.astype(np.float64))
            tol = bound if kind == "abs" else bound * np.abs(w.astype(np.float64))
            ok = err <= tol
            ratio = np.where(err == 0, 0.0, err / np.where(tol > 0, tol, 0.0))
        ok = np.where(special, same, ok)
        ratio = np.where(special, np.where(same, 0.0, np.inf), ratio)
    return ok, ratio


def judge(output: str, got: np.ndarray, want: np.ndarray, rule: Rule, source: str,
          defined: np.ndarray | None = None, alt: np.ndarray | None = None) -> LeafVerdict:
    """Judge `got` (the executor's leaf, lanes on axis 0) against `want` under `rule`.

    `alt` is a second acceptable expectation (the result with float denormals flushed, which
    GLSL 4.30 s4.7.1 and D3D11.3 s3.1.3.3 both allow): an element passes against either."""
    g = np.asarray(got)
    n = g.shape[0] if g.ndim else 1
    g = g.reshape(n, -1)
    if g.dtype.kind == "f":
        with np.errstate(over="ignore"):
            cands = [np.asarray(w, dtype=np.float64).reshape(n, -1).astype(g.dtype)
                     for w in ([want] if alt is None else [want, alt])]
        ok = np.zeros(g.shape, dtype=bool)
        ratio = worst_ulp = None
        for w in cands:
            first = None
            for kind, bound in rule.alternatives:
                a_ok, a_ratio = _alternative(kind, bound, g, w)
                ok |= a_ok
                first = a_ratio if first is None else first
            d = ulp_distance(g, w)
            ratio = first if ratio is None else np.minimum(ratio, first)
            worst_ulp = d if worst_ulp is None else np.minimum(worst_ulp, d)
    else:
        ok = np.zeros(g.shape, dtype=bool)
        for w in [want] if alt is None else [want, alt]:
            w = np.asarray(w).reshape(n, -1)
            ok |= (g.astype(np.int64) == w.astype(np.int64)) if g.dtype.kind != "b" else \
                (g == w.astype(bool))
        ratio = np.where(ok, 0.0, np.inf)
        worst_ulp = None
    lane_ok = ok.all(axis=1)
    mask = np.ones(n, dtype=bool) if defined is None else np.asarray(defined, bool).reshape(n)
    bad = np.flatnonzero(mask & ~lane_ok)
    sel = mask[:, None] & np.ones(g.shape, dtype=bool)
    w_ulp = float(worst_ulp[sel].max()) if worst_ulp is not None and sel.any() else float("nan")
    # A passing element counts at most 1 (it may pass by a later alternative), a failing one
    # more than 1, so sorting by the ratio puts every failure above every pass.
    eff = np.where(ok, np.minimum(ratio, 1.0), np.maximum(ratio, np.nextafter(1.0, 2.0)))
    w_ratio = float(eff[sel].max()) if sel.any() else 0.0
    return LeafVerdict(output, rule.text, source, bad.size == 0, int(mask.sum()), int(bad.size),
                       w_ulp, w_ratio, tuple(int(i) for i in bad[:5]))
