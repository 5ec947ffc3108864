"""`run_case(case, executor_id) -> CaseResult`: the unit of work of the conformance suite.

Stage: conformance (running and judging).  For a function case: build the lanes' inputs (the
header's values or generators, rounded to what the executor reads), run the executor, compute
the expectation (an oracle on the same rounded inputs, literal values, or another executor's
output for "executors agree"), judge every output leaf with the case's rule for that leaf and
executor, and fold the verdicts and the case's `xfail` into a status:

    pass     every leaf within its rule            xfail    failed, and the case expects it
    fail     some leaf outside its rule            xpass    passed, but an xfail was declared
    error    the case could not run (compile error, GL missing, bad generator parameters)
    not_run  the header's [not_run] names this executor, with a reason

`fail`, `xpass` and `error` make the suite fail (a strict xfail).  Cbuffer and image cases
dispatch to `hlslc.conform.kinds`.

Invariants: `run_case` is pure up to the per-process compile caches -- its result depends only
on the case file, the executor id and the run seed -- so `-j N` processes, `--shard K/N` and
pytest items may run cases in any order and split them anywhere.  A `CaseResult` holds plain
data only (it pickles back from a worker process).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
import time
import traceback
from typing import Any

import numpy as np

from hlslc.conform.case import Case, HeaderValueError, render_header_error
from hlslc.conform.compare import EXACT, LeafVerdict, judge
from hlslc.conform.executors import ExecutorUnavailable, input_dtype, prepare, signature
from hlslc.conform.generators import finite_list, generate, input_seed
from hlslc.conform.witness import WitnessRejected
from hlslc.diagnostics import CompileError
from hlslc.record import Record, field
from hlslc.run import contract

FAILING = ("fail", "xpass", "error")


class CaseResult(Record):
    """What one (case, executor) run gave: a plain record for reports and workers."""

    case_id: str
    path: str
    executor: str
    status: str  # pass | fail | xfail | xpass | error | not_run
    message: str = ""  # the error, the xfail/not_run reason, or a one-line failure summary
    verdicts: tuple[LeafVerdict, ...] = ()
    lanes: int = 0
    seed: int = 0
    seconds: float = 0.0
    tags: tuple[str, ...] = ()
    kind: str = "function"
    details: tuple[str, ...] = ()  # failing lanes: inputs, got, expected (a few, as text)
    artifacts: dict[str, Any] = field(default_factory=dict)  # image kind: arrays for the report
    rerun_flags: tuple[str, ...] = ()  # command-line options the run had (--fp, --stable)

    @property
    def worst_ratio(self) -> float:
        return max((v.worst_ratio for v in self.verdicts), default=0.0)

    @property
    def worst_ulp(self) -> float:
        vals = [v.worst_ulp for v in self.verdicts if v.worst_ulp == v.worst_ulp]
        return max(vals, default=float("nan"))

    def rerun(self) -> str:
        """The command that reruns this case alone on this executor with this seed."""
        rel = os.path.relpath(self.path) if not os.path.isabs(self.path) or \
            self.path.startswith(os.getcwd()) else self.path
        extra = "".join(f" {flag}" for flag in self.rerun_flags)
        return f"hlslc conform {rel} --executor {self.executor} --seed {self.seed}{extra}"


# --- inputs -------------------------------------------------------------------------------------

_KIND = {"float": "float", "half": "float", "double": "float", "int": "int", "uint": "uint",
         "bool": "bool"}


def _round(a: np.ndarray, kind: str, dtype: str) -> np.ndarray:
    """Values as the executor reads them: float leaves in its dtype, ints wrapped to 32 bits."""
    if kind == "float":
        with np.errstate(over="ignore"):
            return np.asarray(a, dtype=np.float64).astype(dtype)
    if kind == "bool":
        return np.asarray(a) != 0
    a = np.asarray(a)
    if a.dtype.kind == "f":
        a = a.astype(np.int64)
    return a.astype(np.int64).astype(np.uint32 if kind == "uint" else np.int32)


def build_inputs(case: Case, sig, executor_id: str, run_seed: int) -> dict[str, np.ndarray]:
    """The lanes' inputs for a function case (see the module docstring of generators)."""
    leaves = contract.input_leaves(sig)
    names = [k for k, _ in leaves]
    for key in case.inputs:
        if key not in names:
            raise HeaderValueError(f"[inputs.{key}] is not an input of '{case.function}' "
                                   f"(inputs: {', '.join(names) or 'none'})", key, "inputs")
    spec_of = {}
    for key, t in leaves:
        if key not in case.inputs:
            raise HeaderValueError(f"input '{key}' ({t.hlsl}) of '{case.function}' has no "
                                   f"[inputs.{key}] table", "function")
        spec_of[key] = (case.inputs[key], contract.leaf_shape(t),
                        _KIND[contract.leaf_kind(t).value])
    raw: dict[str, np.ndarray] = {}
    n = None
    if case.cross:
        lists = []
        for key in case.cross:
            spec, shape, kind = spec_of[key]
            base = finite_list(spec, shape, kind)
            if base is None:
                raise HeaderValueError(f"'cross' needs a finite list for '{key}' (values, or gen "
                                       "special / signed_zero / int_edges / choice)", "cross")
            if base.shape[1:] != shape:  # a list of scalars splats over the components
                base = np.broadcast_to(base.reshape((-1,) + (1,) * len(shape)),
                                       (base.shape[0],) + shape)
            lists.append(base)
        grids = np.meshgrid(*[np.arange(len(b)) for b in lists], indexing="ij")
        for key, b, g in zip(case.cross, lists, grids, strict=True):
            raw[key] = b[g.reshape(-1)]
        n = len(next(iter(raw.values())))
    for key, (spec, shape, _kind) in spec_of.items():
        if key in raw or "values" not in spec or spec.get("cycle"):
            continue
        a = np.asarray(spec["values"], dtype=np.float64 if _kind == "float" else None)
        if a.shape[1:] != shape:
            raise HeaderValueError(f"input '{key}': each value must have shape "
                                   f"{shape or 'scalar'}, got {a.shape[1:] or 'scalar'}",
                                   "values", _table(key))
        if n is not None and a.shape[0] != n:
            raise HeaderValueError(f"input '{key}' has {a.shape[0]} values, but the case has "
                                   f"{n} lanes (other inputs or cross); use 'cycle = true' to "
                                   "repeat", "values", _table(key))
        raw[key], n = a, a.shape[0]
    n = case.lanes if n is None else n
    for key, (spec, shape, kind) in spec_of.items():
        if key in raw:
            continue
        if "values" in spec:  # cycle = true
            a = np.asarray(spec["values"], dtype=np.float64 if kind == "float" else None)
            raw[key] = np.resize(a, (n,) + shape)
        else:
            raw[key] = generate(spec, n, shape, kind,
                                input_seed(case.seed, run_seed, case.id, key))
    return {key: _round(raw[key], spec_of[key][2], input_dtype(executor_id)) for key in names}


def _table(key: str) -> str:
    return f"inputs.{key}" if "." not in key else f'inputs."{key}"'


# --- expectations -------------------------------------------------------------------------------

_ORACLES: dict[str, Any] = {}


def load_oracle(case: Case, ref: str):
    """'module:function' (imported) or 'file.py:function' (relative to the case file)."""
    target, _, fname = ref.rpartition(":")
    if target.endswith(".py"):
        path = os.path.normpath(os.path.join(os.path.dirname(case.path), target))
        mod = _ORACLES.get(path)
        if mod is None:
            if not os.path.isfile(path):
                raise HeaderValueError(f"oracle file '{target}' not found beside the case",
                                       "oracle", "expect")
            name = "hlslc_case_oracle_" + str(abs(hash(path)))
            spec = importlib.util.spec_from_file_location(name, path)
            mod = importlib.util.module_from_spec(spec)
            sys.modules[name] = mod
            spec.loader.exec_module(mod)
            _ORACLES[path] = mod
    else:
        mod = importlib.import_module(target)
    fn = getattr(mod, fname, None)
    if fn is None:
        raise HeaderValueError(f"oracle '{ref}': no function '{fname}'", "oracle", "expect")
    return fn


def _arg(name: str, inputs: dict, uniforms: dict):
    """An oracle argument by name: an input leaf, a uniform, or a struct gathered by prefix."""
    if name in inputs:
        a = inputs[name]
        return a.astype(np.float64) if a.dtype.kind == "f" else a
    if name in uniforms:
        return np.asarray(uniforms[name], dtype=np.float64)
    prefix = name + "."
    sub = {k[len(prefix):]: v for k, v in {**uniforms, **inputs}.items() if k.startswith(prefix)}
    if sub:
        return {k: _arg(k, {kk: vv for kk, vv in sub.items() if isinstance(vv, np.ndarray)},
                        {kk: vv for kk, vv in sub.items() if not isinstance(vv, np.ndarray)})
                for k in sub}
    raise ValueError(f"oracle argument '{name}' is neither an input nor a uniform")


def expected(case: Case, executor_id: str, inputs: dict, n: int, run_seed: int):
    """(expected leaves, defined-lanes mask or None, name of what they come from)."""
    exp = case.expect
    if "oracle" in exp:
        fn = load_oracle(case, exp["oracle"])
        args = exp.get("args") or list(inputs)
        try:
            with np.errstate(all="ignore"):
                out = fn(*[_arg(a, inputs, case.uniforms) for a in args],
                         **exp.get("kwargs", {}))
        except (ValueError, TypeError, IndexError, KeyError) as exc:
            raise ValueError(f"oracle {exp['oracle']} failed: {type(exc).__name__}: "
                             f"{exc}") from None
        if not isinstance(out, dict):
            out = {"return": out}
        out = dict(out)
        defined = out.pop("defined", None)
        return {k: np.broadcast_to(np.asarray(v), (n,) + np.shape(v)[1:] if np.ndim(v) else (n,))
                for k, v in out.items()}, defined, f"oracle {exp['oracle']}"
    if "values" in exp:
        out = {}
        for k, v in exp["values"].items():
            a = np.asarray(v, dtype=np.float64)
            if a.shape[0] not in (1, n):
                raise HeaderValueError(f"[expect.values] '{k}' has {a.shape[0]} lanes, the "
                                       f"case {n}", k, "expect.values")
            out[k] = np.broadcast_to(a, (n,) + a.shape[1:])
        return out, None, "literal values"
    ref = exp.get("reference", "numpy-float64")
    dt = input_dtype(ref)
    ref_inputs = {k: (v.astype(dt) if v.dtype.kind == "f" else v) for k, v in inputs.items()}
    return prepare(case, ref)(ref_inputs, case.uniforms), None, f"executor {ref}"


def flush(a: np.ndarray, dtype: str) -> np.ndarray:
    """Float values below the smallest normal of `dtype` replaced by a zero of their sign."""
    a = np.asarray(a)
    if a.dtype.kind != "f":
        return a
    tiny = float(np.finfo(dtype).smallest_normal)
    with np.errstate(invalid="ignore"):
        return np.where(np.abs(a) < tiny, np.copysign(0.0, a), a).astype(a.dtype)


def flushed_expectation(case: Case, executor_id: str, inputs: dict, want: dict, n: int,
                        run_seed: int) -> dict | None:
    """The expectation if the implementation flushes denormals (inputs and results), or None
    when no input or expected value is a denormal of the executor's dtype."""
    dt = input_dtype(executor_id)
    flat = {k: flush(v, dt) for k, v in inputs.items()}
    touched = any(not np.array_equal(flat[k], v, equal_nan=True) for k, v in inputs.items()
                  if v.dtype.kind == "f")
    if touched and "values" not in case.expect:
        want, _d, _o = expected(case, executor_id, flat, n, run_seed)
    alt = {k: flush(np.asarray(v), dt) for k, v in want.items()}
    if not touched and all(np.array_equal(alt[k], np.asarray(v, dtype=np.float64),
                                          equal_nan=True) for k, v in want.items()):
        return None
    return alt


def rule_for(case: Case, output: str, executor_id: str):
    """The last [[compare]] entry matching (output, executor); exact when none does."""
    chosen = (EXACT, "default: exact")
    family = executor_id.split("-", 1)[0]
    for e in case.compare:
        if e.output not in ("*", output) and not output.startswith(e.output + "."):
            continue
        if e.executor not in ("*", executor_id, family):
            continue
        chosen = (e.rule, e.source)
    return chosen


def _fmt(a) -> str:
    a = np.asarray(a)
    if a.ndim == 0:
        return repr(a.item())
    return np.array2string(a, precision=9, separator=", ")


def _details(verdicts, inputs, got, want) -> tuple[str, ...]:
    lines = []
    for v in verdicts:
        if v.passed:
            continue
        for lane in v.first_bad[:3]:
            ins = ", ".join(f"{k}={_fmt(a[lane])}" for k, a in inputs.items())
            g, w = np.asarray(got[v.output][lane]), np.asarray(want[v.output][lane])
            if g.dtype.kind in "biu":
                w = w.astype(g.dtype)
            lines.append(f"lane {lane}: {ins}: {v.output} = {_fmt(g)}, expected {_fmt(w)} "
                         f"({v.rule})")
    return tuple(lines)


# --- the unit of work ---------------------------------------------------------------------------

def run_case(case: Case, executor_id: str, run_seed: int = 0) -> CaseResult:
    """Run one case on one executor and judge it (see the module docstring)."""
    base = dict(case_id=case.id, path=case.path, executor=executor_id, seed=run_seed,
                tags=case.tags, kind=case.kind)
    reason = case.reason_for(case.not_run, executor_id)
    if reason:
        return CaseResult(status="not_run", message=reason, **base)
    t0 = time.perf_counter()
    try:
        if case.kind == "function":
            res = _run_function(case, executor_id, run_seed, base)
        else:
            from hlslc.conform.kinds import run_kind

            res = run_kind(case, executor_id, run_seed, base)
    except CompileError as exc:
        res = CaseResult(status="error", message=str(exc), **base)
    except HeaderValueError as exc:
        res = CaseResult(status="error", message=render_header_error(case.path, exc), **base)
    except WitnessRejected as exc:  # the witness cannot run the program: a failure it may xfail
        res = CaseResult(status="fail", message=str(exc), **base)
    except ExecutorUnavailable as exc:
        res = CaseResult(status="error", message=f"{executor_id} unavailable: {exc}", **base)
    except (ValueError, RuntimeError, TypeError, KeyError) as exc:
        res = CaseResult(status="error", message=f"{type(exc).__name__}: {exc}", **base)
    except Exception as exc:  # noqa: BLE001 -- any crash is an error of this case, reported
        tb = traceback.format_exc(limit=6)
        res = CaseResult(status="error", message=f"internal error: {exc}\n{tb}", **base)
    dt = time.perf_counter() - t0
    return _finish(case, executor_id, res, dt)


def _finish(case: Case, executor_id: str, res: CaseResult, seconds: float) -> CaseResult:
    from hlslc.record import replace

    xfail = case.reason_for(case.xfail, executor_id)
    status, message, details = res.status, res.message, res.details
    if xfail and status == "fail":
        # keep what actually failed beside the reason, so a report shows they still match
        status, message = "xfail", xfail
        details = ((f"failed: {res.message}",) if res.message else ()) + details
    elif xfail and status == "pass":
        status, message = "xpass", f"passed, but [xfail] says: {xfail}"
    return replace(res, status=status, message=message, details=details, seconds=seconds)


def _run_function(case: Case, executor_id: str, run_seed: int, base: dict) -> CaseResult:
    sig = signature(case)
    inputs = build_inputs(case, sig, executor_id, run_seed)
    n = contract.lane_count(inputs, sig)
    got = prepare(case, executor_id)(inputs, case.uniforms)
    want, defined, origin = expected(case, executor_id, inputs, n, run_seed)
    alt = None
    if case.denormals == "either":
        alt = flushed_expectation(case, executor_id, inputs, want, n, run_seed)
    verdicts = []
    if "discarded" in want and "discarded" in got:
        # The eval contract leaves every other output of a discarded lane unspecified: only
        # the lanes the expectation keeps alive are compared (the flag itself always is).
        alive = ~np.asarray(want["discarded"], dtype=bool)
        defined = alive if defined is None else (np.asarray(defined, dtype=bool) & alive)
    for key in want:
        if key not in got:
            raise ValueError(f"the expectation has output '{key}', which {executor_id} did not "
                             f"produce (outputs: {', '.join(got)})")
    for key in got:
        if key not in want:
            if key == "discarded":
                continue
            raise ValueError(f"output '{key}' has no expectation ({origin} gives "
                             f"{', '.join(want) or 'nothing'})")
        rule, source = rule_for(case, key, executor_id)
        verdicts.append(judge(key, got[key], want[key], rule, source,
                              None if key == "discarded" else defined,
                              None if alt is None else alt.get(key)))
    ok = all(v.passed for v in verdicts)
    msg = "" if ok else "; ".join(
        f"{v.output}: {v.failed}/{v.compared} lanes outside '{v.rule}' vs {origin}"
        + (f" (worst {v.worst_ulp:.0f} ulp)" if v.worst_ulp == v.worst_ulp else "")
        for v in verdicts if not v.passed)
    return CaseResult(status="pass" if ok else "fail", message=msg, verdicts=tuple(verdicts),
                      lanes=n, details=() if ok else _details(verdicts, inputs, got, want),
                      **base)
