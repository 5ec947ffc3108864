"""A numeric search for the input that triggers each hazard `passes.hazards` reports.

Stage: conformance (it runs shaders: above `hlslc.run`, below the commands; `hlslc check
--hazards` calls `search`).  The static report says where a shader *can* divide by zero or
normalize a zero vector; this module finds an input that *does*, by evaluating the entry point
on the NumPy backend, and reports what the entry then returns.

How (all of it one seeded, deterministic computation):

1. **A probe module.**  A copy of the module in which every uniform the entry reads becomes a
   per-lane value (a static set from a new parameter of a wrapper entry `hz_entry`), so one
   batched call evaluates thousands of candidate inputs, uniforms included.  At each reported
   site the wrapper records, per lane, the *argument* of the hazard at the execution where it
   came closest: `dot(v, v)` and v for `normalize(v)`, |b| and b for `a / b`, max(|x|, |y|)
   and (x, y) for `pow(x, y)` (pow(0, 0)), and the largest |cos| or -operand for the
   rounding sites (`acos`, `asin`, `sqrt`, a cosine `pow` base).  A site no candidate executes
   keeps its initial value: "not reached".
2. **Candidates.**  Random starts (seeded; NORMAL inputs unit vectors, SV_POSITION a pixel
   with w = 1 -- the semantic ranges), then constructed ones from the first start: each pair
   of same-shaped float inputs made equal or opposite (a light at the surface, toEye = -L,
   FalloffStart = FalloffEnd), each input set to 0, 1e-23, 1e-40 (subnormal), 3e19 or 1e20.
3. **A local minimization.**  From every start, Gauss-Newton on the recorded argument:
   the Jacobian by finite differences in float64, the residual evaluated in float32 d3d (so
   the iterate lands on the float32 input whose *float32* argument is exactly zero, not on
   its float64 neighbour), minimum-norm steps, NORMAL inputs projected back to unit length.
4. **The witness.**  The first candidate (constructed first, then minimized, in order) whose
   float32 d3d argument meets the site's condition (zero; |v|^2 <= 2^-126 or inf; a cosine
   past 1).  It is re-evaluated on the *original* module -- uniforms as uniforms -- in float32
   d3d and ieee, float64, and float32 under `--stable`, so the reported output is the
   shader's, not the probe's.

Cost: lanes are cheap and calls are not (~2 ms each, an emission 15-30 ms), so the search is
a few batched calls -- every start and constructed input in one, per minimization step one
float32 call for the live sites and one float64 call for the slopes of those that did not hit
(a site stops at its first trigger), every witness's probe values and deciding inputs in one
call each; each module is emitted once for both fp modes and the `--stable` module made once.

Invariants: the probe module is used only for the search; every reported value comes from the
original module through `hlslc.run.np.load_function`.  Results are deterministic for a given
seed.  Only float inputs are searched (ints and bools keep their start value).
"""

from __future__ import annotations

import math
import re

import numpy as np

from hlslc.ir import nodes as ir
from hlslc.ir.types import Scalar, Vector, scalar, scalar_of, vector
from hlslc.passes.legalize import Builder, Rewriter
from hlslc.passes.reachable import reachable
from hlslc.passes.stable import rule_of
from hlslc.record import Record, replace
from hlslc.run import contract

LO = 2.0 ** -126  # |v|^2 at or below it has lost bits (flushed to 0 in D3D float32)
_PREFIX = "hzu_"  # parameter names of the lifted uniforms
_EXTREMES = (0.0, 1e-23, 1e-40, 3e19, 1e20)


class Witness(Record):
    """An input that triggers one hazard, and what the entry returns on it."""

    condition: str  # what the argument does there ("the argument is exactly 0")
    how: str  # how the search found it
    varyings: dict  # entry input leaf -> value (one lane, no lane axis)
    uniforms: dict  # uniform leaf ('gLights[0].Direction') -> value
    shown: tuple  # the leaves that decide the site (the rest: the search's start)
    outputs: dict  # "float32 d3d" / "float32 ieee" / "float64" / "--stable" -> {output leaf:
    #                value}, the entry's outputs ('return', 'return.PosH', out parameters)
    argument: float  # the recorded argument (float32 d3d) at the witness


class Finding(Record):
    """The search's answer for one hazard site."""

    reached: bool  # some candidate executed the site
    witnesses: tuple  # a Witness per condition found (most telling first); () for none
    tried: int  # candidates evaluated


# --- the probe module ---------------------------------------------------------------------------

def _site_key(e: ir.Expr, rule: str) -> tuple:
    s = e.span
    return (rule, s.file.path if s is not None else None, s.line if s else 0, s.col if s else 0)


class _Probe:
    """One site's recorded argument: `best` (the closest execution's metric), `val` (its
    residual vector, for the minimization) and the condition that triggers it."""

    def __init__(self, index: int, rule: str, n: int, fkind) -> None:
        self.rule = rule
        self.best = ir.Var(f"hz{index}_best", scalar(fkind), ir.VarKind.STATIC)
        self.val = ir.Var(f"hz{index}_val", vector(fkind, n) if n > 1 else scalar(fkind),
                          ir.VarKind.STATIC)
        self.big = ir.Var(f"hz{index}_big", scalar(fkind), ir.VarKind.STATIC)


class _Instrument(Rewriter):
    def __init__(self, lifted: dict[int, ir.Var], keys: dict[tuple, int]) -> None:
        super().__init__()
        self.lifted, self.keys = lifted, keys
        self.probes: dict[int, _Probe] = {}
        self.building = False

    def node(self, e: ir.Expr) -> ir.Expr:
        if isinstance(e, ir.Load) and id(e.var) in self.lifted:
            return ir.Load(self.lifted[id(e.var)], e.span)
        if self.building or not self.hoist:
            return e
        rule = rule_of(e)
        if rule is None or _site_key(e, rule) not in self.keys:
            return e
        self.building = True
        try:
            return self._record(e, rule, self.keys[_site_key(e, rule)])
        finally:
            self.building = False

    def _record(self, e: ir.Expr, rule: str, index: int) -> ir.Expr:
        b = Builder(self, e.span, f"hz{index}")
        fk = scalar_of(e.type).kind
        if rule in ("normalize", "length"):
            v = b.let(e.args[0], "v")
            d2 = b.let(b.call("dot", v, v), "d2")
            probe = self._probe(index, rule, _size(v.type), fk)
            self._keep_min(b, probe, d2, v)
            self._keep_max(b, probe, d2)
            return replace(e, args=(v,))
        if rule == "divide":
            # (numerator, denominator) at the execution closest to a zero denominator: the
            # minimization drives both to 0 for the 0/0 witness (NaN where x/0 is only inf)
            num, den = b.let(e.lhs, "num"), b.let(e.rhs, "den")
            m = _min_abs(b, den)
            probe = self._probe(index, rule, 2, fk)
            self._keep_min(b, probe, m, b.build(vector(fk, 2), b.comp(num, 0), b.comp(den, 0)))
            return replace(e, lhs=num, rhs=den)
        if rule == "pow":
            x, y = (b.let(a, n) for a, n in zip(e.args, ("x", "y"), strict=True))
            x0, y0 = b.comp(x, 0), b.comp(y, 0)
            m = b.call("max", b.call("abs", x0), b.call("abs", y0))
            probe = self._probe(index, rule, 2, fk)
            self._keep_min(b, probe, m, b.build(vector(fk, 2), x0, y0))
            self._keep_max(b, probe, x0)  # a cosine base past 1
            return replace(e, args=(x, y))
        # cosine / sqrt: how far rounding pushed the operand (|cos| > 1, -(a - b) > 0)
        x = b.let(e.args[0], "x")
        probe = self._probe(index, rule, 1, fk)
        if rule == "cosine":
            self._keep_max(b, probe, b.call("abs", b.comp(x, 0)))
            return replace(e, args=(x,))
        self._keep_max(b, probe, b.un("-", b.comp(x, 0)))
        return replace(e, args=(x,))

    def _probe(self, index: int, rule: str, n: int, fk) -> _Probe:
        if index not in self.probes:
            self.probes[index] = _Probe(index, rule, n, fk)
        return self.probes[index]

    def _keep_min(self, b: Builder, p: _Probe, metric: ir.Expr, val: ir.Expr) -> None:
        best = ir.Load(p.best, b.span)
        body = ir.Block((ir.Assign(best, metric, b.span),
                         ir.Assign(ir.Load(p.val, b.span), _as(b, val, p.val.type), b.span)),
                        b.span)
        self.pending.append(ir.If(b.bin("<", metric, best), body, None, (), b.span))

    def _keep_max(self, b: Builder, p: _Probe, metric: ir.Expr) -> None:
        big = ir.Load(p.big, b.span)
        body = ir.Block((ir.Assign(big, metric, b.span),), b.span)
        self.pending.append(ir.If(b.bin(">", metric, big), body, None, (), b.span))


def _size(t) -> int:
    return t.size if isinstance(t, Vector) else 1


def _as(b: Builder, val: ir.Expr, t) -> ir.Expr:
    return val if val.type == t else b.splat(val, t)


def _min_abs(b: Builder, v: ir.Expr) -> ir.Expr:
    m = b.call("abs", b.comp(v, 0))
    for i in range(1, _size(v.type)):
        m = b.call("min", m, b.call("abs", b.comp(v, i)))
    return m


class ProbeModule(Record):
    """The instrumented module and how to read it."""

    module: ir.Module
    entry: str  # the wrapper's name
    probes: tuple  # (hazard index, _Probe) in hazard order
    uniforms: tuple  # (uniform Var, its lifted parameter name)


def probe_module(module: ir.Module, hazards) -> ProbeModule:
    """`module` instrumented for `hazards` (a list of `passes.hazards.Hazard`, same module)."""
    module = reachable(module)
    entry = module.function(module.entry.name)
    used = _uniforms_read(module)
    lifted = {id(v): ir.Var(_PREFIX + v.name, v.type, ir.VarKind.STATIC, span=v.span)
              for v in used}
    keys = {(h.rule, h.span.file.path, h.span.line, h.span.col): i
            for i, h in enumerate(hazards) if h.span is not None}
    ins = _Instrument(lifted, keys)
    functions = [replace(f, body=ins.block(f.body)) for f in module.functions]
    probes = tuple(sorted(ins.probes.items()))
    span = entry.sig.span
    params, stmts = [], []
    for p in entry.sig.params:
        var = ir.Var(p.var.name, p.var.type, ir.VarKind.PARAM, semantic=p.var.semantic,
                     span=p.var.span)
        params.append(ir.Param(var, p.direction, p.semantic))
    for v in used:
        pv = ir.Var(_PREFIX + v.name, v.type, ir.VarKind.PARAM, span=v.span)
        params.append(ir.Param(pv))
        stmts.append(ir.Assign(ir.Load(lifted[id(v)], span), ir.Load(pv, span), span))
    outs = []
    for _, pr in probes:
        init_best = math.inf
        for var, init in ((pr.best, init_best), (pr.big, -math.inf)):
            stmts.append(ir.Assign(ir.Load(var, span), ir.Literal(var.type, init, span), span))
        zero = ir.Literal(scalar(scalar_of(pr.val.type).kind), 0.0, span)
        stmts.append(ir.Assign(ir.Load(pr.val, span),
                               zero if isinstance(pr.val.type, Scalar)
                               else ir.Splat(zero, pr.val.type, span), span))
        for var in (pr.best, pr.val, pr.big):
            ov = ir.Var("o_" + var.name, var.type, ir.VarKind.PARAM, span=span)
            params.append(ir.Param(ov, ir.ParamDir.OUT))
            outs.append((ov, var))
    result = None
    if entry.sig.return_type.hlsl != "void":
        result = ir.Var("hz_result", entry.sig.return_type, ir.VarKind.LOCAL, span=span)
        stmts.append(ir.Declare(result, None, span))
    stmts.append(ir.Call(entry.sig, tuple(ir.Load(p.var, span) for p in
                                          params[:len(entry.sig.params)]), result, span))
    for ov, var in outs:
        stmts.append(ir.Assign(ir.Load(ov, span), ir.Load(var, span), span))
    stmts.append(ir.Return(None if result is None else ir.Load(result, span), span))
    sig = ir.Signature("hz_entry", tuple(params), entry.sig.return_type, span=span)
    wrapper = ir.Function(sig, ir.Block(tuple(stmts), span))
    statics = [ir.Global(v, None) for v in lifted.values()] + \
        [ir.Global(var, None) for _, pr in probes for var in (pr.best, pr.val, pr.big)]
    m = replace(module, functions=(*functions, wrapper),
                globals=(*module.globals, *statics), entry=None, stage=None)
    return ProbeModule(m, "hz_entry", probes, tuple((v, _PREFIX + v.name) for v in used))


def _uniforms_read(module: ir.Module) -> list[ir.Var]:
    from hlslc.ir.walk import nodes

    seen: dict[int, ir.Var] = {}
    for f in module.functions:
        for n in nodes(f.body):
            if isinstance(n, ir.Load) and n.var.kind is ir.VarKind.UNIFORM:
                seen.setdefault(id(n.var), n.var)
    order = {id(v): i for i, v in enumerate(module.uniforms())}
    return sorted(seen.values(), key=lambda v: order.get(id(v), len(order)))


# --- the input space ----------------------------------------------------------------------------

class _Space:
    """The float leaves of the wrapper's inputs as one flat float64 vector per lane."""

    def __init__(self, sig: ir.Signature, pm: ProbeModule) -> None:
        self.leaves = []  # (key, type, shape, offset, size, semantic)
        self.fixed = {}  # non-float leaves: key -> value per lane (0)
        sems = _semantics(sig)
        off = 0
        for key, t in contract.input_leaves(sig):
            shape = contract.leaf_shape(t)
            if not contract.leaf_kind(t).is_float:
                self.fixed[key] = (shape, contract.leaf_kind(t))
                continue
            size = int(np.prod(shape)) if shape else 1
            self.leaves.append((key, t, shape, off, size, sems.get(key)))
            off += size
        self.dim = off
        self.uniform_names = {name for _, name in pm.uniforms}

    def arrays(self, x: np.ndarray, dtype, lanes_last: bool = False) -> dict[str, np.ndarray]:
        """The wrapper's inputs for the rows of x, or for the columns of x when `lanes_last`
        (a function without inputs runs one lane: x then has one row)."""
        n = x.shape[1] if lanes_last else x.shape[0]
        # Converted once, lanes last: each leaf is then a view the runtime takes as it is
        # (rows of lanes, the evaluation dtype), not a strided slice converted twice.
        xt = x.astype(dtype, copy=False) if lanes_last else np.ascontiguousarray(x.T, dtype=dtype)
        out = {key: np.moveaxis(xt[off:off + size].reshape(shape + (n,)), -1, 0)
               for key, _t, shape, off, size, _s in self.leaves}
        for key, (shape, kind) in self.fixed.items():
            out[key] = np.zeros((n,) + shape, dtype=np.int32 if kind.is_integer else bool)
        return out

    def random(self, rng, n: int) -> np.ndarray:
        x = np.empty((n, self.dim))
        for _key, _t, shape, off, size, sem in self.leaves:
            sem = (sem or "").upper()
            if sem.startswith("SV_POSITION"):
                v = np.column_stack([rng.uniform(0, 256, n), rng.uniform(0, 256, n),
                                     rng.uniform(0, 1, n), np.ones(n)])[:, :size]
            elif sem.startswith("NORMAL"):
                v = _unit(rng.normal(size=(n, size)))
            elif len(shape) == 2:  # a matrix: the identity, perturbed
                v = (np.eye(*shape).reshape(-1) + rng.uniform(-0.1, 0.1, (n, size)))
            else:
                # Uniforms and varyings alike (colours, weights, unit-range material
                # parameters, distances, directions, positions) in [0.05, 1]: a parameter
                # documented as [0, 1] (roughness, R0) stays valid, so a witness is not an
                # out-of-range parameter's NaN, and points and ranges of one scale make the
                # range-limited code (a light within its FalloffEnd) run; the minimization
                # and the extremes leave the box.
                v = rng.uniform(0.05, 1.0, (n, size))
            x[:, off:off + size] = v
        return x

    def project(self, x: np.ndarray) -> np.ndarray:
        """The semantic ranges: NORMAL inputs unit length, SV_POSITION.w = 1; float32."""
        x = x.astype(np.float32).astype(np.float64)
        normals = False
        for _key, _t, _shape, off, size, sem in self.leaves:
            sem = (sem or "").upper()
            if sem.startswith("NORMAL"):
                x[:, off:off + size] = _unit(x[:, off:off + size])
                normals = True
            elif sem.startswith("SV_POSITION") and size == 4:
                x[:, off + 3] = 1.0
        # Only a unit vector needs rounding again (1.0 is a float32)
        return x.astype(np.float32).astype(np.float64) if normals else x

    def constructed(self, base: np.ndarray) -> tuple[np.ndarray, list[tuple[str, ...]]]:
        """Rows from one start: each free leaf at the extremes, each pair of same-shaped
        leaves made equal or opposite (a NORMAL input paired too: parallel vectors); with
        the leaves each row changed."""
        # Each row as (leaf, offset, size, source offset or -1, sign, constant), then all
        # rows written at once: ten thousand rows copied one by one cost more than their
        # evaluation.
        specs: list[tuple] = []
        free = [lf for lf in self.leaves if not (lf[5] or "").upper().startswith(
            ("NORMAL", "SV_POSITION"))]
        normals = [lf for lf in self.leaves if (lf[5] or "").upper().startswith("NORMAL")]
        normal_keys = {(n[0], n[3]) for n in normals}
        for i, (k, _t, shape, off, size, _s) in enumerate(free):
            for v in _EXTREMES:
                specs.append((k, off, size, -1, 0.0, v))
            for k2, _t2, shape2, off2, size2, _s2 in free[i + 1:] + normals:
                if shape2 == shape:
                    for sign in (1.0, -1.0):
                        specs.append((k, off, size, off2, sign, 0.0))
                        if (k2, off2) not in normal_keys:
                            specs.append((k2, off2, size2, off, sign, 0.0))
        if not specs:
            return np.empty((0, self.dim)), []
        _k, offs, sizes, srcs, signs, consts = (np.array(c) for c in zip(*specs, strict=True))
        sizes = sizes.astype(np.intp)
        rows = np.repeat(base[None], len(specs), axis=0)
        r = np.repeat(np.arange(len(specs)), sizes)
        within = np.arange(int(sizes.sum())) - np.repeat(np.cumsum(sizes) - sizes, sizes)
        src = np.repeat(srcs, sizes)
        copied = np.repeat(signs, sizes) * base[np.where(src >= 0, src + within, 0)]
        rows[r, np.repeat(offs, sizes) + within] = np.where(src >= 0, copied,
                                                            np.repeat(consts, sizes))
        return rows, [(spec[0],) for spec in specs]

    def split(self, x: np.ndarray) -> tuple[dict, dict]:
        """One lane as (varyings, uniforms) of the original entry."""
        var, uni = {}, {}
        for key, _t, shape, off, size, _s in self.leaves:
            value = x[off:off + size].reshape(shape) if shape else float(x[off])
            root = re.match(r"[A-Za-z_]\w*", key).group(0)
            if root in self.uniform_names:
                uni[key[len(_PREFIX):]] = value
            else:
                var[key] = value
        for key, (shape, kind) in self.fixed.items():  # ints and bools: 0, as searched
            value = np.zeros(shape, dtype=np.int32 if kind.is_integer else bool)
            root = re.match(r"[A-Za-z_]\w*", key).group(0)
            if root in self.uniform_names:
                uni[key[len(_PREFIX):]] = value if shape else value.item()
            else:
                var[key] = value
        return var, uni


def _semantics(sig: ir.Signature) -> dict[str, str]:
    """Input leaf key -> semantic (a parameter's, or a struct field's)."""
    out = {}
    for p in sig.params:
        t = p.var.type
        if getattr(t, "fields", None):
            for f in t.fields:
                if getattr(f, "semantic", None):
                    out[f"{p.var.name}.{f.name}"] = f.semantic
        elif p.var.semantic or p.semantic:
            out[p.var.name] = p.var.semantic or p.semantic
    return out


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.where(n > 0, v / np.where(n > 0, n, 1), np.eye(v.shape[-1])[0])


# --- the search ---------------------------------------------------------------------------------

class _Eval:
    """The probe module evaluated in float32 d3d (the residual) and float64 ieee (slopes)."""

    def __init__(self, pm: ProbeModule) -> None:
        from hlslc.run import np as run_np

        self.pm = pm
        self.ev = {k: run_np.load_function(pm.module, pm.entry, dtype=d, fp=fp)
                   for k, (d, fp) in {"32": ("float32", "d3d"), "64": ("float64", "ieee")}.items()}
        self.space = _Space(pm.module.function(pm.entry).sig, pm)
        self.count = 0

    def probes(self, x: np.ndarray, which: str = "32", lanes_last: bool = False
               ) -> dict[int, tuple]:
        """hazard index -> (best, val, big) per lane of x (its rows; its columns when
        `lanes_last`, the layout `_perturbed` builds)."""
        dtype = np.float32 if which == "32" else np.float64
        out: dict[int, list] = {i: [[], [], []] for i, _ in self.pm.probes}
        step = 32768  # one call for every batch the search makes (a call costs ~2 ms)
        n = x.shape[1] if lanes_last else x.shape[0]
        for s in range(0, n, step):
            part = x[:, s:s + step] if lanes_last else x[s:s + step]
            res = self.ev[which](self.space.arrays(part, dtype, lanes_last), {})
            for i, pr in self.pm.probes:
                for j, var in enumerate((pr.best, pr.val, pr.big)):
                    out[i][j].append(np.asarray(res["o_" + var.name], dtype=np.float64))
        self.count += n
        return {i: tuple(np.concatenate(parts) for parts in v) for i, v in out.items()}


_CONDITIONS = {  # rule -> the conditions of its argument, most telling first
    "normalize": ("zero", "overflow"), "length": ("zero", "overflow"),
    "divide": ("nan", "zero"),
    "pow": ("zero", "cosine"), "cosine": ("cosine",), "sqrt": ("negative",)}


def _condition(rule: str, cond: str, best: np.ndarray, big: np.ndarray,
               val: np.ndarray) -> np.ndarray:
    """Per lane: whether the float32 argument meets condition `cond` of the site's rule."""
    with np.errstate(invalid="ignore"):
        if cond == "nan":  # 0 / 0: the denominator and the numerator both exactly 0
            return (best == 0) & (val.reshape(len(best), -1)[:, 0] == 0)
        if cond == "zero":
            return best <= (LO if rule in ("normalize", "length") else 0.0)
        if cond == "overflow":
            return big == np.inf
        if cond == "cosine":
            return big > 1
        return big > 0


def _describe(cond: str, best: float, big: float) -> tuple[str, float]:
    if cond == "nan":
        return "numerator and denominator are exactly 0 (0/0)", best
    if cond == "zero":
        return ("the argument is exactly 0" if best == 0
                else f"|v|^2 = {best:.3g} underflows float32"), best
    if cond == "overflow":
        return "|v|^2 overflows float32 (inf)", big
    if cond == "cosine":
        return f"the cosine is 1 + {big - 1:.3g}", big
    return f"the operand is {-big:.3g} < 0", big


def search(module: ir.Module, hazards, *, seed: int = 0, starts: int = 8,
           iterations: int = 10) -> list[Finding]:
    """A `Finding` per hazard of `module`'s entry (see the module docstring)."""
    if module.entry is None or not hazards:
        return [Finding(False, (), 0) for _ in hazards]
    pm = probe_module(module, hazards)
    ev = _Eval(pm)
    sp = ev.space
    rng = np.random.default_rng(seed)
    if sp.dim == 0:  # no float input at all: the one input there is, nothing to minimize
        starts, iterations = 1, 0
    x0 = sp.project(sp.random(rng, starts))
    rows, changed = sp.constructed(x0[0])
    cand = sp.project(np.vstack([x0, rows]))
    got = ev.probes(cand)
    rules = {i: pr.rule for i, pr in pm.probes}
    found: dict[tuple[int, str], tuple] = {}
    reached: dict[int, bool] = {}
    for i, rule in rules.items():
        best, val, big = got[i]
        reached[i] = bool(np.any((best < np.inf) | (big > -np.inf)))
        for cond in _CONDITIONS[rule]:
            hit = np.flatnonzero(_condition(rule, cond, best, big, val))
            if hit.size:
                j = int(hit[0])
                how = f"random start {j}" if j < starts else "constructed: " + ", ".join(
                    k.removeprefix(_PREFIX) for k in changed[j - starts]) + " changed"
                found[(i, cond)] = (cand[j], how, () if j < starts else changed[j - starts])
    # The minimization aims at each site's first condition that drives its recorded
    # argument to zero (0/0 for a division, a zero vector, pow(0, 0)).
    todo = [(i, _CONDITIONS[pr.rule][0]) for i, pr in pm.probes
            if reached[i] and _CONDITIONS[pr.rule][0] in ("zero", "nan")
            and (i, _CONDITIONS[pr.rule][0]) not in found]
    if todo and iterations:
        found.update(_minimize(ev, x0, todo, iterations))
    tried = ev.count
    picked = []  # (site, condition, x, how, changed); an input meeting two conditions: once
    for i in range(len(hazards)):
        seen = []
        for cond in _CONDITIONS.get(rules.get(i), ()):
            if (i, cond) in found and not any(np.array_equal(found[(i, cond)][0], x)
                                              for x in seen):
                seen.append(found[(i, cond)][0])
                picked.append((i, cond, *found[(i, cond)]))
    ws = list(zip((j for j, *_ in picked), _witnesses(module, ev, picked), strict=True))
    return [Finding(reached.get(i, False), tuple(w for j, w in ws if j == i), tried)
            for i in range(len(hazards))]


def _minimize(ev: _Eval, x0: np.ndarray, todo: list[tuple[int, str]], iterations: int) -> dict:
    """Gauss-Newton on each site's recorded argument from every start (see the docstring).

    Each start is followed twice: by the minimum-norm step (moves every input the argument
    depends on a little) and by the sparse step (moves only the n inputs with the largest
    slopes, n the argument's size).  The sparse one is what lands on an exact float32 zero of
    a difference: b - a = 0 needs b to become a's float32 value, which moving both halfway
    and rounding each rarely gives."""
    sp = ev.space
    rules = {i: pr.rule for i, pr in ev.pm.probes}
    s = len(x0)
    conds = dict(todo)
    xs = {i: np.vstack([x0, x0]) for i, _c in todo}
    found: dict[tuple[int, str], tuple] = {}
    start = np.vstack([x0, x0])
    for it in range(iterations):
        live = [i for i, c in todo if (i, c) not in found]
        if not live:
            break
        # First the float32 residuals of every live site's rows (one call): a site whose
        # rows hit stops here, before its slopes are paid for.
        p32 = ev.probes(np.vstack([xs[i] for i in live]))
        stepping = []
        for k, i in enumerate(live):
            best, val, big = (a[k * 2 * s:(k + 1) * 2 * s] for a in p32[i])
            hit = np.flatnonzero(_condition(rules[i], conds[i], best, big, val))
            if hit.size:  # the witness that moved least from its start
                moved = np.abs(xs[i][hit] - start[hit]).max(axis=1)
                j = int(hit[np.argmin(moved)])
                kind = "sparse " if j >= s else ""
                found[(i, conds[i])] = (xs[i][j], f"{kind}Gauss-Newton from random start "
                                      f"{j % s}, {it} step{'s' if it != 1 else ''}", ())
            elif it + 1 < iterations:  # a step is taken only where it is tried again
                stepping.append((i, best, val))
        if not stepping:
            continue
        # One float64 call for the slopes of every stepping site: each row and its D
        # neighbours.
        base = np.vstack([xs[i] for i, _b, _v in stepping])
        h = 1e-6 * np.maximum(1.0, np.abs(base))
        p64 = ev.probes(_perturbed(base, h), "64", lanes_last=True)
        for k, (i, best, val) in enumerate(stepping):
            rows = slice(k * 2 * s, (k + 1) * 2 * s)
            v64 = p64[i][1].reshape(len(stepping), 2 * s, sp.dim + 1, -1)[k]
            jac = (v64[:, 1:, :] - v64[:, :1, :]) / h[rows][:, :, None]  # (2S, D, n)
            jac = np.nan_to_num(np.swapaxes(jac, 1, 2), nan=0.0, posinf=0.0, neginf=0.0)
            r = np.nan_to_num(val.reshape(2 * s, -1), nan=0.0)
            step = np.vstack([_min_norm(jac[:s], r[:s]), _sparse(jac[s:], r[s:])])
            ok = np.isfinite(step).all(axis=1) & (best < np.inf)
            xs[i] = sp.project(np.where(ok[:, None], xs[i] + step, xs[i]))
    return found


def _perturbed(base: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Each row of `base` (R, D) followed by its D neighbours (input d moved by h[r, d]),
    R * (D + 1) lanes, as one (D, lanes) float64 array: the lanes-last layout the runtime
    reads without a copy.  The values are bit for bit those of base + h * eye (the row
    itself and the unmoved inputs are base + h * 0, which turns -0 into 0)."""
    r, d = base.shape
    xt = np.repeat((base + h * 0.0).T[:, :, None], d + 1, axis=2)  # (D, R, D + 1)
    idx = np.arange(d)
    xt[idx[:, None], np.arange(r)[None, :], (idx + 1)[:, None]] = (base + h).T
    return xt.reshape(d, r * (d + 1))


def _min_norm(jac: np.ndarray, r: np.ndarray) -> np.ndarray:
    """-J^+ r per row (J: (S, n, D)), lightly regularized."""
    jjt = jac @ np.swapaxes(jac, 1, 2)
    lam = 1e-12 * (np.trace(jjt, axis1=1, axis2=2)[:, None, None] + 1e-300)
    sol = np.linalg.solve(jjt + lam * np.eye(jjt.shape[-1])[None], r[:, :, None])
    return -(np.swapaxes(jac, 1, 2) @ sol)[:, :, 0]


def _sparse(jac: np.ndarray, r: np.ndarray) -> np.ndarray:
    """The Newton step in the n inputs of largest slope only (least squares), per row."""
    out = np.zeros((jac.shape[0], jac.shape[2]))
    n = jac.shape[1]
    for row in range(jac.shape[0]):
        cols = np.argsort(-np.linalg.norm(jac[row], axis=0), kind="stable")[:n]
        a = jac[row][:, cols]
        if not np.any(a):
            continue
        sol, *_ = np.linalg.lstsq(a, -r[row], rcond=None)
        out[row, cols] = sol
    return out


def _witnesses(module, ev: _Eval, picked: list) -> list[Witness]:
    """The Witness of each picked (site, condition, input, how, changed), all of them from
    one probe call and one float64 call for the deciding leaves; the outputs from the original
    module, each fp mode loaded once (a call per witness and mode: the uniforms differ)."""
    from hlslc.passes.pipeline import user_rewrites
    from hlslc.run import np as run_np

    if not picked:
        return []
    sp = ev.space
    xs = np.array([x for _i, _c, x, _h, _ch in picked])
    p = ev.probes(xs)
    deciding = _deciding(ev, [i for i, *_ in picked], xs)
    name = module.entry.name
    # The entry's own functions only (what the compile module holds besides -- the other
    # stage's entry, say -- would be emitted for nothing); their code, so their values, are
    # those of the whole module.
    module = reachable(module)
    stable = user_rewrites(module, stable=True)
    fns = {label: run_np.load_function(m, name, dtype=d, fp=fp) for label, m, d, fp in (
        ("float32 d3d", module, "float32", "d3d"), ("float32 ieee", module, "float32", "ieee"),
        ("float64", module, "float64", "ieee"), ("--stable", stable, "float32", "d3d"))}
    out = []
    for k, (i, cond, x, how, changed) in enumerate(picked):
        condition, argument = _describe(cond, float(p[i][0][k]), float(p[i][2][k]))
        varyings, uniforms = sp.split(x)
        lanes = {key: np.asarray(v)[None] for key, v in varyings.items()}
        outputs = {}
        for label, fn in fns.items():
            res = fn(lanes, uniforms)
            outputs[label] = {key: np.asarray(a, np.float64)[0] for key, a in res.items()
                              if np.asarray(a).dtype.kind == "f"}
        shown = tuple(dict.fromkeys(
            [c[len(_PREFIX):] if c.startswith(_PREFIX) else c for c in changed] +
            list(deciding[k])))[:6]
        out.append(Witness(condition, how, varyings, uniforms, shown, outputs, argument))
    return out


def _deciding(ev: _Eval, sites: list[int], xs: np.ndarray, limit: int = 6) -> list[tuple]:
    """Per row of xs: the input leaves its site's argument depends on there (largest slope
    first), from one float64 call over every row and its D neighbours."""
    sp = ev.space
    if sp.dim == 0:
        return [() for _ in sites]
    h = 1e-6 * np.maximum(1.0, np.abs(xs))  # (K, D)
    got = ev.probes(_perturbed(xs, h), "64", lanes_last=True)
    out = []
    for k, i in enumerate(sites):
        rows = slice(k * (sp.dim + 1), (k + 1) * (sp.dim + 1))
        best, val = got[i][0][rows], got[i][1][rows]
        v = np.nan_to_num(val.reshape(sp.dim + 1, -1))
        slope = np.abs(v[1:] - v[:1]).sum(axis=1) / h[k]
        b = np.nan_to_num(best, posinf=0.0)
        slope += np.abs(b[1:] - b[0]) / h[k]
        weights = []
        for key, _t, _shape, off, size, _s in sp.leaves:
            w = float(slope[off:off + size].max()) if size else 0.0
            if w > 0:
                weights.append((-w, key))
        keys = [c[len(_PREFIX):] if c.startswith(_PREFIX) else c for _, c in sorted(weights)]
        out.append(tuple(keys[:limit]))
    return out


def render_value(v) -> str:
    """A compact value: 0.125, (1, 0, 0), nan."""
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    parts = [f"{float(c):.7g}" for c in a]
    return parts[0] if a.size == 1 and np.ndim(v) == 0 else "(" + ", ".join(parts) + ")"


def render_outputs(out: dict) -> str:
    """One executor's outputs: the value alone for a plain 'return', else 'key = value, ...'."""
    if list(out) == ["return"]:
        return render_value(out["return"])
    return ", ".join(f"{k} = {render_value(v)}" for k, v in out.items())


def all_finite(out: dict) -> bool:
    return all(bool(np.all(np.isfinite(v))) for v in out.values())


def render_input(w: Witness) -> str:
    """The deciding leaves of a witness, 'gLights[0].Direction = (...), pin.PosW = (...)'."""
    values = {**w.uniforms, **w.varyings}
    return ", ".join(f"{k} = {render_value(values[k])}" for k in w.shown if k in values)
