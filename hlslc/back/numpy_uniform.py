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
* `batch_plan(loop, u, safe)`: whether a lane-invariant loop's iterations are independent
  except for `r = r + e` reductions (then `numpy_batch` runs them as an array axis), and
  `batch_safe(module)`: the functions whose code is correct with lanes of two axes.
* `cheap`, `root_var`, `has_divergent_exit`, `contains`: small structural queries.

Invariants: results are sets and dicts of ids used only for membership tests, never iterated
into output, so the emitted text stays deterministic.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.types import Array, Struct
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
                # a RW resource written anywhere is per-lane state too: its reads are never
                # memoized and no call runs once for all lanes (hlslc.run.np_texture.buf_store)
                if v is not None and v.kind in (ir.VarKind.STATIC, ir.VarKind.RESOURCE):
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
        if v.kind in (ir.VarKind.STATIC, ir.VarKind.RESOURCE):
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



# --- loops evaluated with the iteration as an array axis ----------------------------------------

# Runtime functions that read a value's rank (its type) off `ndim` or take the lane count from
# the last axis alone: they need lanes to be one axis, so code using them is never batched.
_RANK_BOUND_INTRINSICS = frozenset({"mul", "all", "any"})


class BatchPlan:
    """How `hlslc.back.numpy` evaluates one loop with its iterations as an array axis.

    `counters`: the variables the step assigns (their values are enumerated first);
    `reductions`: id(Assign) -> (variable, addend, variable first) for each `r = r + e`;
    `locals`: ids of the variables the body declares; `tainted`: ids of the variables whose
    value differs between iterations (the counters and body locals computed from them)."""

    __slots__ = ("counters", "reductions", "locals", "tainted")

    def __init__(self, counters, reductions, locals_, tainted) -> None:
        self.counters = counters
        self.reductions = reductions
        self.locals = locals_
        self.tainted = tainted


def _reads(e: ir.Expr) -> set[int]:
    return {id(x.var) for x in nodes(e) if isinstance(x, ir.Load)}


def _rank_bound(e: ir.Expr, u: Uniformity) -> bool:
    """An expression whose NumPy code needs the lanes to be one axis (see `batch_safe`)."""
    for x in nodes(e):
        if isinstance(x, ir.Intrinsic) and x.name in _RANK_BOUND_INTRINSICS:
            return True
        if isinstance(x, ir.Construct) and not isinstance(x.type, (Struct, Array)):
            return True  # rt.vec counts lanes on the last axis
        if isinstance(x, ir.Index) and not isinstance(x.index, ir.Literal) and \
                not u.uniform(x.index):
            return True  # rt.gather
    return False


def _plain_target(t: ir.Expr) -> bool:
    """Targets rewritten without rt.seti/setc/scatter (which count lanes on the last axis)."""
    while isinstance(t, ir.Member):
        t = t.base
    return isinstance(t, ir.Load)


def batch_safe(module: ir.Module, written: set[int]) -> frozenset[int]:
    """ids of the signatures of functions whose emitted code is correct whatever the shape of
    the lane part of their values, so a batched loop may call them with lanes (K, L): no
    discard (an effect per lane), no static writes, none of `_rank_bound`, only plain
    assignment targets; and every callee batch-safe too (a greatest fixpoint)."""
    if written:
        return frozenset()
    by_sig = {id(f.sig): f for f in module.functions}
    ok: set[int] = set()
    for k, f in by_sig.items():
        u = Uniformity(f, written)
        bad = False
        for s in statements(f.body):
            if isinstance(s, ir.Discard):
                bad = True
            elif isinstance(s, ir.Assign):
                bad = not _plain_target(s.target)
            elif isinstance(s, ir.Call):
                bad = any(not _plain_target(a) for a, p in zip(s.args, s.callee.params,
                                                               strict=True)
                          if p.direction is not ir.ParamDir.IN)
            if not bad:
                bad = any(isinstance(x, ir.Expr) and _rank_bound(x, u)
                          for x in _stmt_exprs(s))
            if bad:
                break
        if not bad:
            ok.add(k)
    changed = True
    while changed:
        changed = False
        for k in sorted(ok, key=lambda k: by_sig[k].sig.name):
            f = by_sig[k]
            if any(isinstance(s, ir.Call) and id(s.callee) not in ok
                   for s in statements(f.body)):
                ok.discard(k)
                changed = True
    return frozenset(ok)


def _stmt_exprs(s: ir.Stmt):
    """The expressions directly under statement `s` (not those of nested statements)."""
    if isinstance(s, ir.Declare):
        return [s.init] if s.init is not None else []
    if isinstance(s, ir.Assign):
        return [s.target, s.value]
    if isinstance(s, ir.Call):
        return list(s.args)
    if isinstance(s, ir.If):
        return [s.cond]
    if isinstance(s, ir.Loop):
        return [s.cond] if s.cond is not None else []
    if isinstance(s, ir.Return):
        return [s.value] if s.value is not None else []
    return []


def _reduction(s: ir.Assign):
    """(variable, addend, variable first) when `s` is `r = r + e` or `r = e + r`."""
    if not isinstance(s.target, ir.Load) or not isinstance(s.value, ir.Binary) or \
            s.value.op != "+":
        return None
    v = s.target.var
    lhs, rhs = s.value.lhs, s.value.rhs
    if isinstance(lhs, ir.Load) and lhs.var is v and id(v) not in _reads(rhs):
        return v, rhs, True
    if isinstance(rhs, ir.Load) and rhs.var is v and id(v) not in _reads(lhs):
        return v, lhs, False
    return None


def batch_plan(loop: ir.Loop, u: Uniformity, safe: frozenset[int]) -> BatchPlan | None:
    """A plan when `loop`'s iterations are independent except for `r = r + e` reductions, so
    they can run at once with the iteration as an array axis; None keeps the plain loop.

    Proved here: the loop is lane-invariant (`u`) and tests first with no condition prelude;
    the step only assigns locals (the counters) that the body does not assign, and neither
    the step nor the condition reads what the body writes, so the iterations' counter values
    can be enumerated before the body runs.  The body is straight-line (no if, loop, break,
    continue, return or discard), assigns only its own locals (plain targets) and
    reductions; a reduction's variable is read nowhere else in the body; every callee is
    batch-safe.  Counter-dependent values never reach Python control flow (no lazy select on
    them) and index only through `rt.at_iter` (a lane-invariant index)."""
    if u.loop_varying.get(id(loop), True) or not loop.test_first or loop.cond is None or \
            loop.cond_prelude.stmts:
        return None
    counters: list[ir.Var] = []
    for s in loop.step.stmts:
        if not isinstance(s, ir.Assign) or not isinstance(s.target, ir.Load) or \
                s.target.var.kind is not ir.VarKind.LOCAL:
            return None
        if s.target.var not in counters:
            counters.append(s.target.var)
    counter_ids = {id(v) for v in counters}
    if not counters:
        return None
    locals_: set[int] = set()
    reductions: dict[int, tuple] = {}
    reduced: set[int] = set()
    tainted = set(counter_ids)
    stmts = []
    stack: list[ir.Stmt] = [loop.body]
    while stack:  # the body in source order; only blocks may nest
        s = stack.pop()
        if isinstance(s, ir.Block):
            stack.extend(reversed(s.stmts))
            continue
        if not isinstance(s, (ir.Declare, ir.Assign, ir.Call)):
            return None
        stmts.append(s)
    for s in stmts:
        if any(_rank_bound(x, u) or _counter_control(x, u, tainted)
               for x in _stmt_exprs(s)):
            return None
        if isinstance(s, ir.Declare):
            locals_.add(id(s.var))
            if s.init is not None and _reads(s.init) & tainted:
                tainted.add(id(s.var))
        elif isinstance(s, ir.Assign):
            red = _reduction(s)
            root = root_var(s.target)
            if red is not None and id(red[0]) not in locals_ and \
                    red[0].kind is ir.VarKind.LOCAL:
                if id(red[0]) in reduced or id(red[0]) in counter_ids:
                    return None
                reduced.add(id(red[0]))
                reductions[id(s)] = red
                continue
            if root is None or id(root) not in locals_ or not _plain_target(s.target):
                return None
            if (_reads(s.value) | _reads(s.target)) & tainted:
                tainted.add(id(root))
        else:
            if id(s.callee) not in safe:
                return None
            reads: set[int] = set()
            for a, p in zip(s.args, s.callee.params, strict=True):
                if p.direction is not ir.ParamDir.IN:
                    root = root_var(a)
                    if root is None or id(root) not in locals_ or not _plain_target(a):
                        return None
                reads |= _reads(a)
            outs = [root_var(a) for a, p in zip(s.args, s.callee.params, strict=True)
                    if p.direction is not ir.ParamDir.IN]
            if s.result is not None:
                if id(s.result) not in locals_:
                    return None
                outs.append(s.result)
            if reads & tainted:
                tainted.update(id(v) for v in outs)
    # A reduction variable is read only by its own update; the step and the condition read
    # nothing the body writes.
    for s in stmts:
        for x in _stmt_exprs(s):
            if _reads(x) & reduced and id(s) not in reductions:
                return None
    written = locals_ | reduced
    for s in loop.step.stmts:
        if _reads(s.value) & written:
            return None
    if _reads(loop.cond) & written:
        return None
    return BatchPlan(tuple(counters), reductions, frozenset(locals_), frozenset(tainted))


def _counter_control(e: ir.Expr, u: Uniformity, tainted: set[int]) -> bool:
    """A counter-dependent value that the emitted code would read as one Python value: the
    condition of a lazy select, or a lane-invariant index that is not a literal."""
    for x in nodes(e):
        if isinstance(x, ir.Select) and u.uniform(x.cond) and _reads(x.cond) & tainted:
            return True
    return False
