"""Moves of dead locals in emitted NumPy code, so the runtime may reuse their arrays.

Stage: backend (NumPy), the last step of `hlslc.back.numpy.emit_numpy`.  The runtime writes a
result into an operand's array only when that array is a temporary nobody else can see
(`hlslc.run.np_rt._scratch`: its reference count).  A named local is never such a temporary,
even at its last use: `v = (v / d)` allocated a new array while the old one died a moment
later.  This pass runs a liveness analysis on the emitted Python itself -- exactly the code
that runs, masks, merges, memo lookups and all -- and rewrites a load of a local that is dead
after that load into a *move*, `(v, (v := None))[0]`: the value is handed over and the name
cleared, so the consumer sees a temporary.  A binary `+ - * /` with a moved operand becomes
`rt.add_(a, b)` (and sub_, mul_, div_), which writes into an operand that fits
(`np_rt.Runtime.add_`); the scratch-aware runtime methods (max, min, normalize, pow, ...) and
user functions (whose parameters are then the only holders) receive moved values as they are.

Invariants:
* Liveness is conservative: a load is moved only when no path of the emitted Python reads the
  name again before it is rebound -- both arms of an `if` (masked code runs both, one after the
  other, and a plain `if` is a branch: both are counted), loop back edges to a fixed point,
  `break`/`continue` targets, and every name a `return` packs.  A wrong "dead" could only turn
  a later read into None, a loud TypeError, never a silently shared array.
* Only function locals (parameters and names the function assigns) are moved: a module
  constant or zero value is never rebound.  Nothing inside a lazy construct (`a if c else b`,
  `and`/`or`, lambdas, comprehensions) is moved, and loads there count as uses.
* Moving changes no value: the runtime reuses an array only when its reference count proves
  the move left it without any other holder (a struct, the memo, another local, a view).
"""

from __future__ import annotations

import ast

# Runtime methods that may write their result into a temporary operand (np_rt.Runtime).
_INTO = frozenset({"max", "min", "normalize", "pow", "pow_nn", "add_", "sub_", "mul_",
                   "div_", "select"})
_BINOPS = {ast.Add: "add_", ast.Sub: "sub_", ast.Mult: "mul_", ast.Div: "div_"}
_LAZY = (ast.IfExp, ast.BoolOp, ast.Lambda, ast.ListComp, ast.SetComp, ast.DictComp,
         ast.GeneratorExp)


def add_moves(source: str) -> str:
    """`source` (an emitted module) with dead loads of locals moved (see the module doc)."""
    tree = ast.parse(source)
    lines = source.split("\n")
    edits: dict[int, str] = {}
    for fn in tree.body:
        if isinstance(fn, ast.FunctionDef):
            _Function(fn, lines, edits).run()
    if not edits:
        return source
    for lineno, text in edits.items():
        lines[lineno - 1] = text
    return "\n".join(lines)


def _loads(node: ast.AST, out: list, parent=None, field=None) -> None:
    """Name loads under `node` in Python's evaluation order, as (Name, parent, movable)."""
    if isinstance(node, ast.Name):
        if isinstance(node.ctx, ast.Load):
            out.append((node, parent, field))
        return
    if isinstance(node, _LAZY):
        for sub in ast.walk(node):
            if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Load):
                out.append((sub, None, None))
        return
    if isinstance(node, ast.Call):
        _loads(node.func, out, node, "func")
        for k, a in enumerate(node.args):
            _loads(a, out, node, k)
        for kw in node.keywords:
            _loads(kw.value, out, node, "kw")
        return
    if isinstance(node, ast.Dict):
        for k, v in zip(node.keys, node.values, strict=True):
            if k is not None:
                _loads(k, out, node, "key")
            _loads(v, out, node, "value")
        return
    if isinstance(node, ast.NamedExpr):
        _loads(node.value, out, node, "value")
        return
    for name, value in ast.iter_fields(node):  # BinOp left/right, Subscript value/slice, ...
        if isinstance(value, list):
            for v in value:
                if isinstance(v, ast.AST):
                    _loads(v, out, node, name)
        elif isinstance(value, ast.AST):
            _loads(value, out, node, name)


def _stores(targets) -> set[str]:
    names: set[str] = set()
    for t in targets:
        for sub in ast.walk(t):
            if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                names.add(sub.id)
    return names


def _movable(parent, field) -> bool:
    """Whether a load in this position may be moved: an operand of + - * /, an argument of a
    runtime method that may write into it, or an argument of a user function."""
    if isinstance(parent, ast.BinOp):
        return type(parent.op) in _BINOPS
    if isinstance(parent, ast.Call) and isinstance(field, int):
        f = parent.func
        if isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name) and \
                f.value.id == "rt":
            return f.attr in _INTO
        if isinstance(f, ast.Name) and f.id.startswith(("f_", "bf_")):
            return field >= 2  # (g, m, parameters...)
    return False


class _Move(ast.NodeTransformer):
    """Replaces the chosen Name nodes by moves and their binary operators by runtime calls."""

    def __init__(self, chosen: set[int]) -> None:
        self.chosen = chosen

    def visit_Name(self, node: ast.Name):
        if id(node) not in self.chosen:
            return node
        move = ast.Subscript(
            value=ast.Tuple(elts=[ast.Name(node.id, ast.Load()),
                                  ast.NamedExpr(ast.Name(node.id, ast.Store()),
                                                ast.Constant(None))], ctx=ast.Load()),
            slice=ast.Constant(0), ctx=ast.Load())
        return move

    def visit_BinOp(self, node: ast.BinOp):
        moved = any(isinstance(x, ast.Name) and id(x) in self.chosen
                    for x in (node.left, node.right))
        self.generic_visit(node)
        if not moved:
            return node
        return ast.Call(func=ast.Attribute(ast.Name("rt", ast.Load()), _BINOPS[type(node.op)],
                                           ast.Load()),
                        args=[node.left, node.right], keywords=[])


class _Function:
    def __init__(self, fn: ast.FunctionDef, lines: list[str], edits: dict[int, str]) -> None:
        self.fn = fn
        self.lines = lines
        self.edits = edits
        self.locals = {a.arg for a in fn.args.args}
        for sub in ast.walk(fn):
            if isinstance(sub, ast.Name) and isinstance(sub.ctx, ast.Store):
                self.locals.add(sub.id)
        self.chosen: dict[ast.stmt, set[int]] = {}

    def run(self) -> None:
        self.block(self.fn.body, frozenset(), None, None, record=True)
        for stmt, chosen in self.chosen.items():
            if not chosen or stmt.lineno != stmt.end_lineno:
                continue
            text = self.lines[stmt.lineno - 1]
            indent = text[:len(text) - len(text.lstrip())]
            if len(indent) != stmt.col_offset or len(text.rstrip()) != stmt.end_col_offset:
                continue  # not alone on its line: left as it is
            new = _Move(chosen).visit(stmt)
            self.edits[stmt.lineno] = indent + ast.unparse(ast.fix_missing_locations(new))

    # -- backward liveness over the structured Python --

    def block(self, stmts, live: frozenset, brk, cont, record: bool) -> frozenset:
        for s in reversed(stmts):
            live = self.stmt(s, live, brk, cont, record)
        return live

    def stmt(self, s: ast.stmt, live: frozenset, brk, cont, record: bool) -> frozenset:
        if isinstance(s, ast.Return):
            return self.simple(s, [s.value] if s.value else [], set(), frozenset(), record)
        if isinstance(s, ast.Break):
            return brk if brk is not None else live
        if isinstance(s, ast.Continue):
            return cont if cont is not None else live
        if isinstance(s, ast.Assign):
            return self.simple(s, [s.value] + [t for t in s.targets
                                               if not isinstance(t, (ast.Name, ast.Tuple))],
                               _stores(s.targets), live, record)
        if isinstance(s, ast.Expr):
            return self.simple(s, [s.value], set(), live, record)
        if isinstance(s, ast.Pass):
            return live
        if isinstance(s, ast.If):
            a = self.block(s.body, live, brk, cont, record)
            b = self.block(s.orelse, live, brk, cont, record)
            return self.simple(s, [s.test], set(), a | b, record=False)
        if isinstance(s, ast.For):
            after_else = self.block(s.orelse, live, brk, cont, record=False)
            head = live | after_else
            targets = _stores([s.target])
            while True:  # the live set at the loop head, to a fixed point
                body_in = self.block(s.body, head, live, head, record=False)
                new = head | (body_in - targets) | after_else
                if new == head:
                    break
                head = new
            if record:
                self.block(s.body, head, live, head, record=True)
                self.block(s.orelse, live, brk, cont, record=True)
            return self.simple(s, [s.iter], set(), head, record=False)
        # Anything else (never emitted today): every name it mentions is live, nothing moves.
        names = {n.id for n in ast.walk(s) if isinstance(n, ast.Name)}
        return live | names

    def simple(self, s, exprs, stores: set[str], live_out: frozenset, record: bool):
        """Live-in of a statement that evaluates `exprs` then binds `stores`; records the
        loads it may move."""
        loads: list = []
        for e in exprs:
            _loads(e, loads)
        if record:
            last: dict[str, int] = {}
            for k, (n, _p, _f) in enumerate(loads):
                last[n.id] = k
            chosen = self.chosen.setdefault(s, set())
            for k, (n, parent, field) in enumerate(loads):
                x = n.id
                if last[x] != k or x not in self.locals or x == "rt":
                    continue
                if (x in live_out and x not in stores) or not _movable(parent, field):
                    continue
                chosen.add(id(n))
        return (live_out - stores) | {n.id for n, _p, _f in loads}
