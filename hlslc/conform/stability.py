"""`hlslc bench hazards`: every hard conformance case on every executor, without and with --stable.

Stage: conformance (over the runner; it lives here, not in `hlslc.bench`, because the
benchmarks sit below the conformance package in the import layers and this table runs cases).
`run_hazards(quick) -> str` runs each case tagged `hard` (conformance/cases/hard/) on NumPy
float16/32/64 in the d3d and ieee modes, GL and the glslang witness, without and with
`--stable`, each judged by the case's own rules against its float64 oracle (the exact
mathematics, with the limit at the singular point).  `hlslc bench hazards` writes the section
to docs/bench/hazards.md and splices it into docs/stability.md (`hlslc.bench.ELSEWHERE`).

Invariants: a cell shows lane 0's first output component as the executor returned it, with
`ok` when every lane is within the case's rule, `FAIL` when some lane is not; float16 is judged
by the same rules although they are float32 bounds (so it shows where half precision is not
enough) and is left out of the totals.  The witness cannot apply --stable (it compiles the HLSL
itself): its --stable cell says n/a.  Deterministic: cases sorted by id, seed 0.
"""

from __future__ import annotations

import math
import os

import numpy as np

from hlslc.bench import REPO_ROOT, header

HARD = os.path.join(REPO_ROOT, "conformance", "cases", "hard")
COLUMNS = [("numpy-float16", "d3d"), ("numpy-float16", "ieee"), ("numpy-float32", "d3d"),
           ("numpy-float32", "ieee"), ("numpy-float64", "d3d"), ("numpy-float64", "ieee"),
           ("gl", None), ("glslang", None)]
_LABEL = {"numpy-float16": "f16", "numpy-float32": "f32", "numpy-float64": "f64"}


def _label(executor: str, fp: str | None) -> str:
    return f"{_LABEL[executor]} {fp}" if fp else executor


def _num(x: float) -> str:
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.4g}"


def _first(out: dict) -> float:
    key = "return" if "return" in out else sorted(out)[0]
    return float(np.asarray(out[key], dtype=np.float64).reshape(len(out[key]), -1)[0, 0])


def outcome(case, executor: str, fp: str | None, stable: bool) -> tuple[str, bool | None]:
    """(cell text, passed) of one hard case on one executor; passed None: not runnable."""
    from hlslc.conform.executors import prepare, signature
    from hlslc.conform.runner import build_inputs, run_case
    from hlslc.record import replace
    from hlslc.run import contract

    if stable and executor == "glslang":
        return "n/a", None
    c = replace(case, stable=stable, fp=fp or case.fp, not_run={}, xfail={})
    res = run_case(c, executor, 0)
    if res.status == "error":
        return "error", False
    inputs = build_inputs(c, signature(c), executor, 0)
    got = prepare(c, executor)(inputs, c.uniforms)
    assert contract.lane_count(inputs, signature(c)) >= 1
    ok = res.status == "pass"
    return f"{_num(_first(got))} {'ok' if ok else 'FAIL'}", ok


def _limit(case) -> str:
    from hlslc.conform.executors import signature
    from hlslc.conform.runner import build_inputs, expected
    from hlslc.record import replace
    from hlslc.run import contract

    c = replace(case, stable=True)
    inputs = build_inputs(c, signature(c), "numpy-float64", 0)
    n = contract.lane_count(inputs, signature(c))
    want, _defined, _origin = expected(c, "numpy-float64", inputs, n, 0)
    return _num(_first(want))


def hard_cases() -> list:
    from hlslc.conform.case import find_cases, load_case

    cases = [load_case(p) for p in find_cases([HARD])]
    return sorted((c for c in cases if "hard" in c.tags), key=lambda c: c.id)


def run_hazards(quick: bool = False) -> str:
    from hlslc.conform.executors import glslang_available

    cases = hard_cases()
    columns = [col for col in COLUMNS if col[0] != "glslang" or not glslang_available()]
    heads = " | ".join(_label(e, fp) for e, fp in columns)
    rows = {False: [], True: []}
    totals = {False: [0, 0], True: [0, 0]}
    for case in cases:
        limit = _limit(case)
        for stable in (False, True):
            cells = []
            for e, fp in columns:
                text, ok = outcome(case, e, fp, stable)
                cells.append(text)
                if ok is not None and e != "numpy-float16":
                    totals[stable][0] += ok
                    totals[stable][1] += 1
            name = case.id.split("/", 1)[1]
            rows[stable].append(f"| {name} | {limit} | " + " | ".join(cells) + " |")
    out = [header("Hard cases: every executor without and with --stable"), "",
           f"{len(cases)} cases of conformance/cases/hard/, lane 0's first output component "
           "(`ok`: every lane of the case within its rule of the float64 limit, `FAIL`: some "
           "lane is not).  *limit* is the case's float64 oracle (hard_oracles.py).  glslang "
           "cannot take --stable (n/a).", ""]
    for stable in (False, True):
        passed, total = totals[stable]
        out += [f"### {'With' if stable else 'Without'} --stable", "",
                f"Within tolerance on float32/float64/GL/glslang: **{passed} of {total}** runs.",
                "", f"| case | limit | {heads} |",
                "|---|---|" + "---|" * len(columns), *rows[stable], ""]
    out += ["### Causes", "", "| case | what happens |", "|---|---|"]
    out += [f"| {c.id.split('/', 1)[1]} | {' '.join(c.description.split())} |" for c in cases]
    return "\n".join(out) + "\n"
