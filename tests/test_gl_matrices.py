"""Acceptance 3: matrices on GL against a float64 NumPy oracle.

For every shape RxC in 1..4 x 1..4 and both packings of a cbuffer matrix M, one generated
function computes every `mul` form (row vector, column vector, matrix by matrix of every
compatible shape on either side), `transpose`, every `(floatAxB)M` truncation, row indexing
`M[i]` (constant and dynamic), `M._mRC`, component-wise `*` and `+`, and matrix/vector
constructors -- on M read from the cbuffer and on a matrix A given per lane.  Hypothesis draws
the values.  Copies (transpose, indexing, truncation, constructors) must be exact; products
must be within a float32 accumulation bound of the float64 oracle.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_glsl_kit import function, intr, ld, lit, module

from hlslc.ir import nodes as ir
from hlslc.ir.types import FLOAT, INT, VOID, ScalarKind, matrix, vector
from hlslc.run.gl import load_function

EPS32 = 2.0**-24


def vec(n):
    return vector(ScalarKind.FLOAT, n)


def mat(r, c):
    return matrix(ScalarKind.FLOAT, r, c)


def build(R: int, C: int, major: str):
    M = ir.Var("M", mat(R, C), ir.VarKind.UNIFORM, True, major=major, cbuffer="cbM")
    ins = {"vr": vec(R), "vc": vec(C), "A": mat(R, C), "idx": INT}
    for k in range(1, 5):
        ins[f"N{k}"] = mat(C, k)
        ins[f"P{k}"] = mat(k, R)
    params = [ir.Param(ir.Var(n, t, ir.VarKind.PARAM)) for n, t in ins.items()]
    pv = {p.var.name: ld(p.var) for p in params}
    outs: list[tuple[str, object, ir.Expr]] = []  # name, oracle(lambda env), expr

    def out(name, expr, oracle, exact):
        outs.append((name, expr, oracle, exact))

    for src, X in (("M", ld(M)), ("A", pv["A"])):
        out(f"{src}_vM", intr("mul", vec(C), pv["vr"], X), lambda e, s=src: e["vr"] @ e[s], 0)
        out(f"{src}_Mv", intr("mul", vec(R), X, pv["vc"]), lambda e, s=src: e[s] @ e["vc"], 0)
        out(f"{src}_T", intr("transpose", mat(C, R), X), lambda e, s=src: e[s].T, 1)
        for i in range(R):
            row = ir.Index(X, lit(i, INT), vec(C))
            out(f"{src}_row{i}", row, lambda e, s=src, i=i: e[s][i], 1)
        out(f"{src}_rowdyn", ir.Index(X, pv["idx"], vec(C)),
            lambda e, s=src: e[s][e["idx"]], 1)
    for r in range(R):
        for c in range(C):
            el = ir.Index(ir.Index(ld(M), lit(r, INT), vec(C)), lit(c, INT), FLOAT)
            out(f"m{r}{c}", el, lambda e, r=r, c=c: e["M"][r, c], 1)
    for a in range(1, R + 1):
        for b in range(1, C + 1):
            if (a, b) != (R, C):
                out(f"trunc{a}x{b}", ir.Truncate(ld(M), mat(a, b)),
                    lambda e, a=a, b=b: e["M"][:a, :b], 1)
    for k in range(1, 5):
        out(f"MN{k}", intr("mul", mat(R, k), ld(M), pv[f"N{k}"]),
            lambda e, k=k: e["M"] @ e[f"N{k}"], 0)
        out(f"PM{k}", intr("mul", mat(k, C), pv[f"P{k}"], ld(M)),
            lambda e, k=k: e[f"P{k}"] @ e["M"], 0)
    out("MxA", ir.Binary("*", ld(M), pv["A"], mat(R, C)), lambda e: e["M"] * e["A"], 0)
    out("MpA", ir.Binary("+", ld(M), pv["A"], mat(R, C)), lambda e: e["M"] + e["A"], 0)
    rows = tuple(ir.Index(pv["A"], lit(i, INT), vec(C)) for i in range(R))
    out("ctor_rows", ir.Construct(mat(R, C), rows), lambda e: e["A"], 1)
    if R * C <= 4:
        out("ctor_flat", ir.Construct(vec(R * C), (pv["A"],)), lambda e: e["A"].reshape(-1), 1)
    scalars = tuple(ir.Index(ir.Index(pv["A"], lit(i, INT), vec(C)), lit(j, INT), FLOAT)
                    for i in range(R) for j in range(C))
    out("ctor_scalars", ir.Construct(mat(R, C), scalars), lambda e: e["A"], 1)

    oparams = [ir.Param(ir.Var(n, x.type, ir.VarKind.PARAM), ir.ParamDir.OUT)
               for n, x, _, _ in outs]
    body = [ir.Assign(ld(p.var), x) for p, (_, x, _, _) in zip(oparams, outs, strict=True)]
    f = function("Matrices", params + oparams, VOID, body)
    cb = ir.CBuffer("cbM", 0, (M,))
    return module([f], cbuffers=[cb]), ins, outs


_CACHE: dict = {}


def evaluator(R, C, major):
    key = (R, C, major)
    if key not in _CACHE:
        m, ins, outs = build(R, C, major)
        _CACHE[key] = (load_function(m, "Matrices"), ins, outs)
    return _CACHE[key]


SHAPES = [(r, c, mj) for r in range(1, 5) for c in range(1, 5) for mj in ("row", "column")]


@pytest.mark.gl
@pytest.mark.parametrize("R,C,major", SHAPES, ids=[f"{r}x{c}-{m}" for r, c, m in SHAPES])
@settings(max_examples=3)
@given(seed=st.integers(0, 2**32 - 1))
def test_matrix_forms_match_float64_oracle(R, C, major, seed):
    ev, ins, outs = evaluator(R, C, major)
    rng = np.random.default_rng(seed)
    n = 8
    inputs = {}
    for name, t in ins.items():
        if name == "idx":
            inputs[name] = rng.integers(0, R, n).astype(np.int32)
        else:
            shape = (t.size,) if hasattr(t, "size") else (t.rows, t.cols)
            inputs[name] = rng.uniform(-4, 4, (n,) + shape).astype(np.float32)
    M = rng.uniform(-4, 4, (R, C)).astype(np.float32)
    got = ev(inputs, {"M": M})
    for lane in range(n):
        env = {k: v[lane].astype(np.float64) for k, v in inputs.items() if k != "idx"}
        env["idx"] = int(inputs["idx"][lane])
        env["M"] = M.astype(np.float64)
        absenv = {k: np.abs(v) if isinstance(v, np.ndarray) else v for k, v in env.items()}
        for name, _, oracle, exact in outs:
            want = np.asarray(oracle(env)).reshape(got[name][lane].shape)
            g = got[name][lane].astype(np.float64)
            if exact:
                np.testing.assert_array_equal(g, want, err_msg=f"{name} lane {lane}")
            else:
                # |fl(sum a_i b_i) - sum a_i b_i| <= K * eps * sum |a_i b_i| (K = 4 terms)
                bound = 5 * EPS32 * np.abs(np.asarray(oracle(absenv))).reshape(g.shape) + 1e-30
                err = np.abs(g - want)
                assert np.all(err <= bound), f"{name} lane {lane}: {g} vs {want}"
