"""Loops run with the iteration as an array axis: the NumPy writer's batched code.

Stage: backend (NumPy).  `BatchWriter` is the part of `hlslc.back.numpy`'s function writer
(a base class, like `numpy_expr.ExprWriter`) that writes a loop `numpy_uniform.batch_plan`
proved to have independent iterations, and the `bf_*` copies of the functions such a loop
calls.  The plain loop

    for (i = A; i < B; ++i) { ...; r += e; }

becomes: the counter values the plain loop would take, enumerated in Python (a lane-invariant
loop: no lane work); then, when K iterations by the chunk's lanes fit the runtime's cache
budget (`rt.batch_ok`), the body once, its values with lanes (K, L) -- K iterations by L lanes
(`rt.ax` gives every value from before the loop an iteration axis of 1, `rt.at_iter` picks
`gLights[i]` per iteration, literals and zero values have module-level copies `bkf_*`,
`bz_*`), then each reduction's K parts added one by one in iteration order (`rt.slices`);
otherwise the plain body once per enumerated iteration.

Invariants:
* Batched and plain code compute the same bits: per element the same operations in the same
  order, and a reduction adds its parts in the loop's order (tests/test_numpy_codegen.py).
* Inside batched code every value has two lane axes, so a value never meets one whose lanes
  are a single axis; code whose runtime functions need that (`numpy_uniform.batch_safe`) is
  never batched.
* Memo keys are the objects the expression reads (never their `rt.ax` views, new in every
  chunk), so lane-invariant work is still done once per evaluator call.
"""

from __future__ import annotations

from hlslc.back.numpy_names import func_name
from hlslc.back.numpy_uniform import BatchPlan
from hlslc.ir import nodes as ir
from hlslc.ir.types import Type
from hlslc.ir.walk import nodes
from hlslc.record import Record, field


class BatchCtx(Record, frozen=False):  # (records: `dataclasses` costs ~8 ms to import)
    """Code whose values have lanes (K, L) (see `numpy_uniform.batch_plan`): a whole `bf_*`
    copy of a function (`plan` None), or the body of a loop run with its iterations as an axis."""

    g: str  # the name of the g of this code ('#n' gives lanes (1, L))
    plan: BatchPlan | None = None
    counters: dict[int, str] = field(default_factory=dict)  # id(var) -> its stacked values
    rows: str = ""  # the list of the iterations' counter values
    outer_mask: str | None = None  # the loop's own (one lane axis) mask


class BatchWriter:
    """Batched-code methods of `hlslc.back.numpy._FunctionWriter` (see the module docstring)."""

    def zero(self, t: Type) -> str:
        z = self.mw.zero(t)
        return self.mw.batched(z) if self.bmode is not None else z

    def _var_ref(self, v: ir.Var) -> str:
        b = self.bmode
        if b is None:
            return super()._var_ref(v)
        if v.kind in (ir.VarKind.UNIFORM, ir.VarKind.STATIC):
            return f"rt.ax({super()._var_ref(v)})"
        if id(v) in b.counters:
            return b.counters[id(v)]
        if b.plan is None or id(v) in b.plan.locals:
            return self.name(v)
        # A value from before the loop: lanes (L,) -> (1, L); a lane-invariant one once per
        # call, so what the callees memoize by its identity is found again in the next chunk.
        if self.mu.var_uniform(v):
            return self._memo_code(f"rt.ax({self.name(v)})", [self.name(v)])
        return f"rt.ax({self.name(v)})"

    def _deps(self, roots) -> list[str]:
        if self.bmode is None:
            return super()._deps(roots)
        # The objects themselves (not their `rt.ax` views, new in every chunk) key the memo.
        seen: dict[int, str] = {}
        for r in roots:
            for x in nodes(r):
                if isinstance(x, ir.Load) and x.var.kind in (ir.VarKind.LOCAL,
                                                             ir.VarKind.PARAM):
                    seen.setdefault(id(x.var), self.bmode.counters.get(id(x.var))
                                    or self.name(x.var))
        return list(seen.values())

    def e_Literal(self, e: ir.Literal) -> str:
        name = super().e_Literal(e)
        return self.mw.batched(name) if self.bmode is not None else name

    def e_Index(self, e: ir.Index) -> str:
        b = self.bmode
        if b is None or b.plan is None or not any(
                isinstance(x, ir.Load) and id(x.var) in b.plan.tainted for x in nodes(e.index)):
            return super().e_Index(e)
        # An index that differs per iteration (lane-invariant within one): the base, read
        # before the loop (batch_plan checks), is picked per iteration and stacked.
        idx = self.expr(e.index)
        self.bmode = None
        base = self.expr(e.base)
        self.bmode = b
        return f"rt.at_iter({base}, {idx})"

    def _batched_loop(self, s: ir.Loop, plan: BatchPlan) -> None:
        """Enumerate the counters' values as the plain loop would (Python control, lane-
        invariant); then, when the (K, L) arrays fit the runtime's budget (`rt.batch_ok`),
        run the body once for all iterations and add each reduction's K parts in iteration
        order (the plain loop's sums, bit for bit), else run the body once per enumerated
        iteration, as the plain loop does."""
        m_in = self.mask
        rows = self.temp("bi")
        self.line(f"{rows} = []")
        it = self.temp("i")
        self.line(f"for {it} in rt.iterations():")
        self.indent += 1
        self.line(f"if not rt.u({self.expr(s.cond)}):")
        self.line("    break")
        counters = ", ".join(self._var_ref(v) for v in plan.counters)
        self.line(f"{rows} = {rows} + [({counters},)]")
        self.block(s.step)
        self.indent -= 1
        self.line("else:")
        fname = func_name(self.fn.sig.name, self.fn.sig.overload)
        self.line(f"    rt.runaway({fname!r}, {self._loop_number(s)})")
        self.line(f"if rt.batch_ok(g, {rows}):")
        self.indent += 1
        gb = self.temp("gb")
        self.line(f"{gb} = rt.batch_g(g)")
        stacked = [self.temp("bc") for _ in plan.counters]
        self.mw.sites += 1
        self.uses_memo = True
        self.line(f"{', '.join(stacked)}, = rt.iter_stack(hc, {self.mw.sites}, {rows})")
        bm = None
        if m_in is not None:
            bm = self.temp("m")
            self.line(f"{bm} = rt.ax({m_in})")
        self.bmode = BatchCtx(gb, plan, {id(v): n for v, n in zip(plan.counters, stacked,
                                                                     strict=True)},
                               rows, m_in)
        self.mask = bm
        self.block(s.body)
        self.bmode = None
        self.mask = m_in
        self.indent -= 1
        # Too large for the cache (or no iteration): the plain body per iteration, the
        # counters taken from the enumeration and left at their final values.
        final = self.temp("bf")
        row = self.temp("br")
        self.line("else:")
        self.indent += 1
        self.line(f"{final} = ({counters},)")
        self.line(f"for {row} in {rows}:")
        self.indent += 1
        self.line(f"{counters}, = {row}")
        self.block(s.body)
        self.mask = m_in
        self.indent -= 1
        self.line(f"{counters}, = {final}")
        self.indent -= 1

    def _reduce(self, s: ir.Assign, b: BatchCtx) -> None:
        var, addend, var_first = b.plan.reductions[id(s)]
        t = self.temp("t")
        self.line(f"{t} = {self.expr(addend)}")
        part = self.temp("t")
        saved_mask = self.mask
        self.bmode = None
        self.mask = b.outer_mask
        self.line(f"for {part} in rt.slices({t}, {b.rows}):")
        self.indent += 1
        r = self._var_ref(var)
        self.assign(s.target, f"({r} + {part})" if var_first else f"({part} + {r})")
        self.indent -= 1
        self.bmode = b
        self.mask = saved_mask
