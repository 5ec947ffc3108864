"""Lowering of `switch`: the IR has no switch statement, so each one becomes `if`s.

`SwitchLowering` is mixed into the lowerer (`hlslc.front.lower`).  The selector is evaluated
once into a local; case labels are constant integer expressions converted to the selector's
type (duplicates and a second `default` are errors).  Two forms, both plain IR that every
backend already runs (the NumPy backend under its execution masks):

* **if-chain** -- when no group falls through (every group but the last ends in `break`,
  `return`, `continue` or `discard`) and no `break` stands anywhere but at a group's end:
  `if (s == 1 || s == 2) {...} else if (s == 3) {...} else {default}`.  The trailing
  `break`s are dropped; a `continue` still means the enclosing loop's.  This is the form
  real code nearly always takes, and the GLSL reads like the HLSL.
* **fallthrough loop** -- otherwise: a `do { ... } while (false)` whose body tests each
  group in source order as `if (ft || <labels match>) { ft = true; ... }`.  `ft` (the
  fallthrough flag) turns on at the first group that runs, so the groups after it run too,
  as C fallthrough does, until a `break` leaves the one-trip loop.  `default` matches
  when no label of the switch does, wherever it stands; a last group with `default` is not
  tested at all (whoever reaches it runs it), so a switch whose paths all return ends the
  function.  A `continue` of the enclosing loop
  cannot leave the one-trip loop as itself: it sets a flag and breaks, and
  `if (flag) continue;` after the loop finishes the job.

The switch body is one scope, as in C and C++ (and as FXC and glslang's HLSL front end
accept): a variable declared at the top of one case group is visible in the groups after it,
and keeps its value when control falls through (`case 0: int x = 1; case 1: x += 2;`).  Such
a variable is declared before the switch and its declaration in the group becomes an
assignment, so the IR's block scoping still holds; a group entered directly by its label
skips that assignment and reads zero (C leaves it unspecified; a Declare without an
initializer is zero in the IR).  C++ -- and so DXC -- rejects a label that bypasses an
initialised declaration still in scope; we follow FXC and glslang, which accept it
(docs/semantics.md, "switch").  Nested blocks inside a group remain scopes of their own.

Attributes `[branch]` and `[flatten]` go on the generated `if`s; `[call]` and `[forcecase]`
only choose an implementation in FXC and are accepted and ignored.
"""

from __future__ import annotations

from hlslc.front import ast
from hlslc.front.convert import coerce, is_error
from hlslc.front.scope import Scope
from hlslc.ir import nodes as ir
from hlslc.ir.types import BOOL, INT, Scalar, ScalarKind
from hlslc.ir.walk import map_children, nodes
from hlslc.record import replace
from hlslc.source import Span

_TERMINATORS = (ast.Break, ast.Return, ast.Continue, ast.Discard)
_LOOPS = (ast.For, ast.While, ast.DoWhile)


class _SwitchContext:
    """A switch being lowered in the fallthrough-loop form (the if-chain needs none)."""

    __slots__ = ("depth", "outer_depth", "cont", "span")

    def __init__(self, depth: int, outer_depth: int, span: Span | None) -> None:
        self.depth = depth  # loop_depth inside the one-trip loop
        self.outer_depth = outer_depth  # loop_depth around the switch
        self.cont: ir.Var | None = None  # the continue flag, made on first use
        self.span = span


class SwitchLowering:
    """Statement half for `switch`; see the module docstring."""

    def _s_Switch(self, s: ast.Switch, out: list[ir.Stmt]) -> None:
        sel = self.expr(s.selector)
        if is_error(sel):
            return
        t = sel.type
        if not isinstance(t, Scalar) or t.kind not in (ScalarKind.INT, ScalarKind.UINT,
                                                        ScalarKind.BOOL):
            self.diags.error(f"switch condition type '{t}' requires an integer scalar",
                             s.selector.span)
            return
        if t.kind is ScalarKind.BOOL:
            sel = coerce(sel, INT, self.diags, s.selector.span)
            t = sel.type
        labels = self._case_labels(s, t)
        if labels is None:
            return
        var = self.temp("_switch", t, s.span)
        out.append(ir.Declare(var, sel, s.span))
        attrs = tuple(a for a in self._attrs(s) if a.name in ("branch", "flatten"))
        if _is_chain(s):
            self._chain(s, var, labels, attrs, out)
        else:
            self._fallthrough(s, var, labels, attrs, out)

    def _case_labels(self, s: ast.Switch, t: Scalar) -> list[list[ir.Expr | None]] | None:
        """Each group's labels as literals of the selector's type (None for default)."""
        groups: list[list[ir.Expr | None]] = []
        seen: dict[object, Span | None] = {}
        default_at: Span | None = None
        ok = True
        for case in s.cases:
            row: list[ir.Expr | None] = []
            for label in case.labels:
                if label is None:
                    if default_at is not None:
                        self.diags.error("multiple default labels in one switch", case.span)
                        ok = False
                    default_at = case.span
                    row.append(None)
                    continue
                saved, self._pre = self._pre, []
                e = self.expr(label)
                hoisted, self._pre = self._pre, saved
                if is_error(e):
                    ok = False
                    continue
                value = None if hoisted or not isinstance(e.type, Scalar) \
                    or e.type.kind.is_float else self.const_value(coerce(e, t, self.diags,
                                                                         label.span))
                if value is None or isinstance(value, float):
                    self.diags.error("case label is not a constant integer expression",
                                     label.span)
                    ok = False
                    continue
                value = int(value)
                if value in seen:
                    self.diags.error(f"duplicate case value '{value}'", label.span)
                    ok = False
                    continue
                seen[value] = label.span
                row.append(ir.Literal(t, value, label.span))
            groups.append(row)
        return groups if ok else None

    # --- the two forms ------------------------------------------------------------------------

    def _matches(self, var: ir.Var, labels: list[ir.Expr | None], span) -> ir.Expr | None:
        """`s == a || s == b ...` over the non-default labels (None when there are none)."""
        cond = None
        for lit in labels:
            if lit is None:
                continue
            eq = ir.Binary("==", ir.Load(var, span), lit, BOOL, span)
            cond = eq if cond is None else ir.Binary("||", cond, eq, BOOL, span)
        return cond

    def _group_blocks(self, s: ast.Switch, strip_break: bool,
                      out: list[ir.Stmt]) -> list[ir.Block]:
        """Each group's statements as a Block, all in one scope (the switch body's); the
        declarations a later group names are hoisted into `out`, before the switch."""
        saved, saved_pre = self.scope, self._pre
        self.scope = Scope(saved)
        blocks: list[ir.Block] = []
        try:
            for case in s.cases:
                stmts = list(case.body)
                if strip_break:
                    stmts = _strip_trailing_break(stmts)
                body: list[ir.Stmt] = []
                for sub in stmts:
                    self.stmt(sub, body)
                blocks.append(ir.Block(tuple(body), case.span))
        finally:
            self.scope, self._pre = saved, saved_pre
        return _hoist_shared(blocks, out)

    def _chain(self, s, var, labels, attrs, out) -> None:
        default_block: ir.Block | None = None
        arms: list[tuple[ir.Expr, ir.Block]] = []
        blocks = self._group_blocks(s, True, out)
        for case, row, block in zip(s.cases, labels, blocks, strict=True):
            if any(lit is None for lit in row):
                default_block = block  # the other labels of its group are moot: it matches
                continue
            arms.append((self._matches(var, row, case.span), block))
        tail = default_block
        for cond, block in reversed(arms):
            stmt = ir.If(cond, block, tail, attrs, s.span)
            tail = ir.Block((stmt,), s.span)
        if tail is not None:
            out.extend(tail.stmts)

    def _fallthrough(self, s, var, labels, attrs, out) -> None:
        span = s.span
        ft = self.temp("_fallthrough", BOOL, span)
        ctx = _SwitchContext(self.loop_depth + 1, self.loop_depth, span)
        all_labels = [lit for row in labels for lit in row if lit is not None]
        any_label = self._matches(var, all_labels, span)
        body: list[ir.Stmt] = []
        self._switch_stack().append(ctx)
        self.loop_depth += 1
        try:
            blocks = self._group_blocks(s, False, out)
            last = len(s.cases) - 1
            for i, (case, row, block) in enumerate(zip(s.cases, labels, blocks, strict=True)):
                match = self._matches(var, row, case.span)
                if any(lit is None for lit in row):
                    other = ir.Unary("!", any_label, BOOL, span) if any_label is not None \
                        else ir.Literal(BOOL, True, span)
                    match = other if match is None else ir.Binary("||", match, other, BOOL,
                                                                  span)
                cond = match if i == 0 else ir.Binary("||", ir.Load(ft, span), match, BOOL,
                                                       span)
                if i == last and any(lit is None for lit in row):
                    # A last group with `default` runs whenever control reaches it (a
                    # lane that matched nothing, or fell through): no test, so a body
                    # ending in `return` ends the switch for the return-path check.
                    body.append(block)
                    continue
                if i != last:
                    set_ft = ir.Assign(ir.Load(ft, span), ir.Literal(BOOL, True, span), span)
                    block = ir.Block((set_ft, *block.stmts), block.span)
                body.append(ir.If(cond, block, None, attrs, case.span))
        finally:
            self.loop_depth -= 1
            self._switch_stack().pop()
        out.append(ir.Declare(ft, ir.Literal(BOOL, False, span), span))
        if ctx.cont is not None:
            out.append(ir.Declare(ctx.cont, ir.Literal(BOOL, False, span), span))
        loop = ir.Loop(ir.Block(()), ir.Literal(BOOL, False, span), ir.Block(tuple(body), span),
                       ir.Block(()), False, (), span)
        out.append(loop)
        if ctx.cont is not None:
            then: list[ir.Stmt] = []
            self.emit_continue(span, then)
            out.append(ir.If(ir.Load(ctx.cont, span), ir.Block(tuple(then), span), None, (),
                             span))

    # --- continue inside a switch ---------------------------------------------------------------

    def _switch_stack(self) -> list[_SwitchContext]:
        stack = getattr(self, "_switches", None)
        if stack is None:
            stack = self._switches = []
        return stack

    def emit_continue(self, span: Span | None, out: list[ir.Stmt]) -> bool:
        """Lower a `continue` (called by the lowerer's `continue` statement): inside a
        fallthrough-loop switch it sets the switch's flag and breaks.  False when the
        `continue` has no loop to continue (the caller reports it)."""
        stack = self._switch_stack()
        ctx = stack[-1] if stack else None
        if ctx is None or ctx.depth != self.loop_depth:
            if self.loop_depth == 0:
                return False
            out.append(ir.Continue(span))
            return True
        if ctx.outer_depth == 0:
            return False
        if ctx.cont is None:
            ctx.cont = self.temp("_continue", BOOL, ctx.span)
        out.append(ir.Assign(ir.Load(ctx.cont, span), ir.Literal(BOOL, True, span), span))
        out.append(ir.Break(span))
        return True


def _hoist_shared(blocks: list[ir.Block], out: list[ir.Stmt]) -> list[ir.Block]:
    """Declare before the switch (into `out`) each variable a group declares at its top level
    and a later group reads or writes; its Declare in the group becomes an Assign of the
    initializer (or nothing).  Other declarations stay where they are (IR unchanged)."""
    used_later: set[ir.Var] = set()
    later: list[set[ir.Var]] = []
    for block in reversed(blocks):
        later.append(set(used_later))
        used_later.update(x.var for x in nodes(block) if isinstance(x, ir.Load))
    later.reverse()
    result: list[ir.Block] = []
    writable: dict[ir.Var, ir.Var] = {}  # a shared `const` local: assigned once, in its group
    for block, after in zip(blocks, later, strict=True):
        stmts: list[ir.Stmt] = []
        changed = False
        for st in block.stmts:
            if isinstance(st, ir.Declare) and st.var in after:
                var = st.var
                if var.const:
                    writable[st.var] = var = replace(var, const=False)
                out.append(ir.Declare(var, None, st.span))
                changed = True
                if st.init is not None:
                    stmts.append(ir.Assign(ir.Load(var, st.span), st.init, st.span))
                continue
            stmts.append(st)
        result.append(ir.Block(tuple(stmts), block.span) if changed else block)
    if writable:
        result = [_rename(b, writable) for b in result]
    return result


def _rename(node, names: dict[ir.Var, ir.Var]):
    """`node` with every Load of a var in `names` reading its replacement instead."""
    if isinstance(node, ir.Load) and node.var in names:
        return ir.Load(names[node.var], node.span)
    return map_children(node, lambda child: _rename(child, names))


def _strip_trailing_break(stmts: list[ast.Stmt]) -> list[ast.Stmt]:
    if stmts and isinstance(stmts[-1], ast.Break):
        return stmts[:-1]
    if stmts and isinstance(stmts[-1], ast.Block):
        inner = _strip_trailing_break(list(stmts[-1].stmts))
        return [*stmts[:-1], ast.Block(tuple(inner), span=stmts[-1].span)]
    return stmts


def _ends_in_jump(stmts: tuple[ast.Stmt, ...] | list[ast.Stmt]) -> bool:
    if not stmts:
        return False
    last = stmts[-1]
    if isinstance(last, _TERMINATORS):
        return True
    if isinstance(last, ast.Block):
        return _ends_in_jump(last.stmts)
    return False


def _breaks(stmts, *, skip_last: bool) -> bool:
    """Whether a `break` of this switch stands in `stmts` (not inside a nested loop or
    switch), the last statement's trailing break excepted when `skip_last`."""
    todo: list[ast.Stmt] = list(stmts)
    if skip_last and todo:
        tail = todo.pop()
        if isinstance(tail, ast.Block):
            todo.extend(_strip_trailing_break(list(tail.stmts)))
        elif not isinstance(tail, ast.Break):
            todo.append(tail)
    while todo:
        st = todo.pop()
        if isinstance(st, ast.Break):
            return True
        if isinstance(st, ast.Block):
            todo.extend(st.stmts)
        elif isinstance(st, ast.If):
            todo.append(st.then)
            if st.orelse is not None:
                todo.append(st.orelse)
        # loops and nested switches own the breaks inside them
    return False


def _is_chain(s: ast.Switch) -> bool:
    last = len(s.cases) - 1
    for i, case in enumerate(s.cases):
        if i != last and not _ends_in_jump(case.body):
            return False
        if _breaks(case.body, skip_last=True):
            return False
    return True
