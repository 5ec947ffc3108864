"""Lane-invariance analyses for the NumPy writer (`hlslc.back.numpy`).

Stage: backend (NumPy).  These functions read the IR and decide; they emit nothing.  The
writer asks them which conditions become plain Python control flow, which calls run unmasked,
and which expressions may be memoized once per evaluator call.

* `Uniformity(fn, written_statics)`: which locals of one function hold lane-invariant values
  (a monotone fixpoint), and which loops are divergent (`loop_varying`).  A value is
  lane-invariant when it reads only uniforms, unwritten statics, literals and locals assigned
  such values outside divergent code.  Parameters are per-lane: a function is emitted once for
  every caller, so control flow never relies on a caller's arguments.
* The memo analysis, `Uniformity(..., assumed=, base=, unmemoized=)` with `memo_params`: an `in`
  parameter that every call site passes a lane-invariant value (a greatest fixpoint over the
  module) counts as invariant *for memoization only*; which code is divergent stays the base
  analysis's decision.  A memoized value is keyed by the identity of its inputs, so the
  assumption can only make cache lookups miss, never change a value.
* `written_statics`, `discarding`: ids of static globals some function assigns (per-lane
  variables), and of signatures of functions that may `discard` (an effect: never memoized).
* `cheap`, `root_var`, `has_divergent_exit`, `contains`: small structural queries.

Invariants: results are sets and dicts of ids used only for membership tests, never iterated
into output, so the emitted text stays deterministic.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.walk import nodes, statements


def written_statics(module: ir.Module) -> set[int]:
    """ids of static globals assigned in some function (those are per-lane variables)."""
    out: set[int] = set()
    for fn in module.functions:
        for s in statements(fn.body):
            targets = []
            if isinstance(s, ir.Assign):
                targets.append(s.target)
            elif isinstance(s, ir.Call):
                targets.extend(a for a, p in zip(s.args, s.callee.params, strict=True)
                               if p.direction is not ir.ParamDir.IN)
            for t in targets:
                v = root_var(t)
                if v is not None and v.kind is ir.VarKind.STATIC:
                    out.add(id(v))
    return out


def discarding(module: ir.Module) -> frozenset[int]:
    """ids of the signatures of functions that may `discard` (directly or through a call):
    such calls have an effect besides their results, so they are never memoized."""
    by_sig = {id(f.sig): f for f in module.functions}
    calls = {k: [st.callee for st in statements(f.body) if isinstance(st, ir.Call)]
             for k, f in by_sig.items()}
    out = {k for k, f in by_sig.items()
           if any(isinstance(st, ir.Discard) for st in statements(f.body))}
    changed = True
    while changed:
        changed = False
        for k in by_sig:
            if k not in out and any(id(c) in out for c in calls[k]):
                out.add(k)
                changed = True
    return frozenset(out)


def memo_params(module: ir.Module, written_statics: set[int],
                 unmemoized: frozenset[int]) -> dict[int, frozenset[int]]:
    """Per function (id of its signature): the `in` parameters (ids of their vars) that every
    call site in the module passes a lane-invariant value (a greatest fixpoint).

    Only the memo analysis uses this: a function is emitted once and may also be the entry
    point called with per-lane arguments, so control flow never relies on it; memoized values
    are keyed by the identity of their inputs (`Runtime.key`), which stays correct either way."""
    by_sig = {id(f.sig): f for f in module.functions}
    called: set[int] = set()
    for f in module.functions:
        for st in statements(f.body):
            if isinstance(st, ir.Call):
                called.add(id(st.callee))
    assumed = {k: frozenset(id(p.var) for p in f.sig.params if p.direction is ir.ParamDir.IN)
               if k in called else frozenset() for k, f in by_sig.items()}
    while True:
        new = dict(assumed)
        for k, f in by_sig.items():
            base = Uniformity(f, written_statics)
            mu = Uniformity(f, written_statics, assumed=assumed[k], base=base,
                             unmemoized=unmemoized)
            for st in statements(f.body):
                if not isinstance(st, ir.Call) or id(st.callee) not in new:
                    continue
                drop = {id(p.var) for a, p in zip(st.args, st.callee.params, strict=True)
                        if not mu.uniform(a)}
                if drop & new[id(st.callee)]:
                    new[id(st.callee)] = new[id(st.callee)] - drop
        if new == assumed:
            return assumed
        assumed = new


def cheap(e: ir.Expr) -> bool:
    """Reads that cost less than a cache lookup: names, literals, fields, constant indices."""
    while isinstance(e, (ir.Member, ir.Index)):
        if isinstance(e, ir.Index) and not isinstance(e.index, ir.Literal):
            return False
        e = e.base
    return isinstance(e, (ir.Load, ir.Literal))


def root_var(e: ir.Expr) -> ir.Var | None:
    while isinstance(e, (ir.Member, ir.Index, ir.Swizzle)):
        e = e.base
    return e.var if isinstance(e, ir.Load) else None


# --- uniformity ------------------------------------------------------------------------------


class Uniformity:
    """Which locals of one function hold lane-invariant values (a monotone fixpoint).

    Parameters are assumed per-lane (a function is emitted once for every caller).  A local is
    per-lane when some assignment gives it a per-lane value, or happens inside a divergent
    `if`/loop (masks and merges make values lane-dependent there)."""

    def __init__(self, fn: ir.Function | None, written_statics: set[int], *,
                 assumed: frozenset[int] = frozenset(), base: Uniformity | None = None,
                 unmemoized: frozenset[int] = frozenset()) -> None:
        # `base` given: the memo analysis (see `memo_params`).  Parameters in `assumed` (ids
        # of their vars) are lane-invariant at every call site; which code is divergent, and
        # which calls run unmasked, is the base analysis's decision (it is what the writer
        # emits); a call result is invariant only when the call is memoized (not `unmemoized`).
        self.varying: set[int] = set()
        self.written_statics = written_statics
        self.loop_varying: dict[int, bool] = {}
        self.base = base
        self.unmemoized = unmemoized
        if fn is None:
            return
        for p in fn.sig.params:
            if id(p.var) not in assumed or p.direction is not ir.ParamDir.IN:
                self.varying.add(id(p.var))
        while True:
            before = len(self.varying)
            self._block(fn.body, False)
            if len(self.varying) == before:
                break

    def var_uniform(self, v: ir.Var) -> bool:
        if v.kind is ir.VarKind.UNIFORM:
            return True
        if v.kind is ir.VarKind.STATIC:
            return id(v) not in self.written_statics
        return id(v) not in self.varying

    def uniform(self, e: ir.Expr) -> bool:
        for x in nodes(e):
            if isinstance(x, ir.Load) and not self.var_uniform(x.var):
                return False
        return True

    def _mark(self, target: ir.Expr | None) -> None:
        v = root_var(target) if isinstance(target, ir.Expr) else target
        if v is not None and v.kind in (ir.VarKind.LOCAL, ir.VarKind.PARAM):
            self.varying.add(id(v))

    def _block(self, b: ir.Block, div: bool) -> None:
        for s in b.stmts:
            self._stmt(s, div)

    def _stmt(self, s: ir.Stmt, div: bool) -> None:
        if isinstance(s, ir.Block):
            self._block(s, div)
        elif isinstance(s, ir.Declare):
            if div or (s.init is not None and not self.uniform(s.init)):
                self._mark(s.var)
        elif isinstance(s, ir.Assign):
            if div or not self.uniform(s.value) or not self.uniform(s.target):
                self._mark(s.target)
        elif isinstance(s, ir.Call):
            ins = [a for a, p in zip(s.args, s.callee.params, strict=True)]
            judge = self.base or self
            if div or not all(judge.uniform(a) for a in ins) or self.written_statics or \
                    (self.base is not None and id(s.callee) in self.unmemoized):
                self._mark(s.result)
                for a, p in zip(s.args, s.callee.params, strict=True):
                    if p.direction is not ir.ParamDir.IN:
                        self._mark(a)
        elif isinstance(s, ir.If):
            d = div or not (self.base or self).uniform(s.cond)
            self._block(s.then, d)
            if s.orelse is not None:
                self._block(s.orelse, d)
        elif isinstance(s, ir.Loop):
            if self.base is not None:
                varying = self.base.loop_varying.get(id(s), True)
            else:
                varying = (s.cond is not None and not self.uniform(s.cond)) or \
                    has_divergent_exit(s.body, self)
            self.loop_varying[id(s)] = varying
            d = div or varying
            self._block(s.cond_prelude, d)
            self._block(s.body, d)
            self._block(s.step, d)


def has_divergent_exit(body: ir.Block, u: Uniformity) -> bool:
    """A break/continue of this loop under a per-lane `if` (so lanes leave at different
    iterations)."""
    stack: list[tuple[ir.Stmt, bool]] = [(body, False)]
    while stack:
        s, under = stack.pop()
        if isinstance(s, (ir.Break, ir.Continue)) and under:
            return True
        if isinstance(s, ir.Block):
            stack.extend((x, under) for x in s.stmts)
        elif isinstance(s, ir.If):
            d = under or not u.uniform(s.cond)
            stack.append((s.then, d))
            if s.orelse is not None:
                stack.append((s.orelse, d))
        # nested loops own their break/continue
    return False


def contains(body: ir.Stmt, kinds, own_loop_only: bool = False) -> bool:
    stack = [body]
    while stack:
        s = stack.pop()
        if isinstance(s, kinds):
            return True
        if isinstance(s, ir.Block):
            stack.extend(s.stmts)
        elif isinstance(s, ir.If):
            stack.append(s.then)
            if s.orelse is not None:
                stack.append(s.orelse)
        elif isinstance(s, ir.Loop) and not own_loop_only:
            stack.extend((s.cond_prelude, s.body, s.step))
    return False

