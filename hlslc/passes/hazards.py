"""Analysis: where a shader can produce NaN or inf, or lose its result to under/overflow.

Stage: passes (read-only: it walks a checked module and returns findings; `hlslc check
--hazards` renders them as `FILE:LINE:COL: warning:` diagnostics).  The candidate sites are
exactly the nodes the `--stable` pass rewrites (`passes.stable.rule_of`), so "--stable fixes
it" is true by construction of one shared predicate, never a second list kept in step.  Each
candidate is then kept or dropped by what the program says about its operands:

* `normalize(v)`: dropped when v cannot be zero -- a vertex-stage normal (a NORMAL semantic:
  non-zero by the interface contract) or a uniform point minus a rasterized POSITION (a pixel
  in front of the near plane is never the eye); kept otherwise, with the input that zeroes v
  (`toEye = -lightVec` for a sum of two vectors).
* `a / b`: kept when b can be zero by cancellation or degeneracy -- a difference (`end -
  start`), a variable holding a `length`, a parameter or uniform; dropped when b is a sum with
  a positive constant (`x + 1.0`: zero only for a negative term, which the lighting terms are
  not) or a value bounded away from zero.
* `pow(x, y)`: kept when x can be 0 (a `max(., 0)`, `saturate`, or any non-constant) and y can
  be 0 (not a non-zero constant): pow(0, 0); a cosine base is also flagged for 1 + 2^-23.
* `acos`/`asin`/`sqrt` of cosines: always kept (rounding pushes a cosine past 1).
* `length(v)` and `sqrt` of a sum of squares: not reported on their own (their overflow needs
  |v| > 1.8e19; the hazard shows where a length is divided by).

The `trigger` of a finding is read off the expression's form (a sum `a + b` is zeroed by
`a = -b`); the input that really triggers a site is searched numerically by
`hlslc.conform.hazard_search` (which runs the shader, so it lives above the runtimes), and
`hlslc check` prints that one, falling back to this text without an entry point.

Invariants: findings are in source order (function order, then pre-order), deterministic,
one per site; functions not reachable from the entry (when there is one) are not analysed --
the report is about the shader the defines compile.
"""

from __future__ import annotations

from hlslc.ir import nodes as ir
from hlslc.ir.walk import nodes, statements
from hlslc.passes.reachable import reachable
from hlslc.passes.stable import from_dot, positive_sum, rule_of
from hlslc.record import Record
from hlslc.source import Span


class Hazard(Record):
    """One site: what can go wrong, an input that triggers it, and the --stable rewrite."""

    rule: str  # the --stable rule that rewrites it (passes.stable)
    message: str
    trigger: str  # the input read off the expression, in the shader's names (static)
    fix: str  # what --stable does there
    span: Span | None


_FIX = {
    "normalize": "--stable keeps a zero vector zero and scales |v|^2 out of under/overflow",
    "divide": "--stable replaces a zero denominator by 2^-126 (0/0 becomes 0)",
    "pow": "--stable defines pow(x, 0) = pow(1, y) = 1 and clamps a cosine base to 1",
    "cosine": "--stable clamps the cosine to [-1, 1]",
    "sqrt": "--stable clamps the operand to >= 0",
}


def find_hazards(module: ir.Module) -> list[Hazard]:
    """The hazards of `module` (see the module docstring), in source order."""
    if module.entry is not None:
        module = reachable(module)
    out: list[Hazard] = []
    for f in module.functions:
        env = _definitions(f)
        for n in nodes(f.body):
            if not isinstance(n, ir.Expr):
                continue
            rule = rule_of(n)
            found = None if rule is None else _CHECKS[rule](n, env)
            if found is not None:
                message, trigger = found
                out.append(Hazard(rule, message, trigger, _FIX[rule], n.span))
    return out


def _definitions(f: ir.Function) -> dict[int, list[ir.Expr]]:
    """Var id -> every value assigned to it in `f` (initializer and whole assignments)."""
    env: dict[int, list[ir.Expr]] = {}
    for s in statements(f.body):
        if isinstance(s, ir.Declare) and s.init is not None:
            env.setdefault(id(s.var), []).append(s.init)
        elif isinstance(s, ir.Assign) and isinstance(s.target, ir.Load):
            env.setdefault(id(s.target.var), []).append(s.value)
    return env


def _name(e: ir.Expr) -> str:
    """An operand as the user wrote it, for messages: the source text its span covers (file,
    line, column and length; an operand from a macro expansion quotes the invocation), with
    ' ...' where the span runs past its line.  Without a span (a node a pass made): a
    variable's name, else 'the operand'."""
    s = e.span
    if s is not None:
        line = s.file.line_text(s.line)
        text = line[s.col - 1:s.col - 1 + s.length].strip()
        if text:
            return text if s.col - 1 + s.length <= len(line) else text + " ..."
    while isinstance(e, (ir.Splat, ir.Convert)):
        e = e.value
    return e.var.name if isinstance(e, ir.Load) and e.span is None else "the operand"


def _negated(e: ir.Expr) -> str:
    """-operand, parenthesized unless the operand is a name or a member/element of one."""
    text = _name(e)
    simple = text.replace(".", "").replace("[", "").replace("]", "").replace("_", "")
    return f"-{text}" if simple.isalnum() else f"-({text})"


def _semantic(e: ir.Expr) -> str | None:
    """The semantic of the stage input `e` reads (a parameter or a field of one), if any."""
    if isinstance(e, ir.Load):
        return e.var.semantic
    if isinstance(e, ir.Member) and isinstance(e.base, ir.Load):
        t = e.base.var.type
        for fld in getattr(t, "fields", ()):
            if fld.name == e.name:
                return getattr(fld, "semantic", None)
    return None


def _values(e: ir.Expr, env) -> list[ir.Expr]:
    """What `e` may be: its own node, or every value its local variable is assigned."""
    while isinstance(e, ir.Splat):
        e = e.value
    if isinstance(e, ir.Load) and e.var.kind is ir.VarKind.LOCAL and id(e.var) in env:
        return env[id(e.var)]
    return [e]


def _is_uniform(e: ir.Expr) -> bool:
    while isinstance(e, (ir.Member, ir.Index, ir.Swizzle)):
        e = e.base
    return isinstance(e, ir.Load) and e.var.kind is ir.VarKind.UNIFORM


def _nonzero_vector(v: ir.Expr, env) -> bool:
    for x in _values(v, env):
        sem = (_semantic(x) or "").upper()
        if sem.startswith("NORMAL"):
            continue
        if isinstance(x, ir.Binary) and x.op == "-" and _is_uniform(x.lhs) and \
                (_semantic(x.rhs) or "").upper().startswith("POSITION"):
            continue
        return False
    return True


def _normalize(e: ir.Intrinsic, env):
    v = e.args[0]
    if _nonzero_vector(v, env):
        return None
    parts = _values(v, env)
    trigger = f"{_name(v)} = 0"
    if len(parts) == 1 and isinstance(parts[0], ir.Binary) and parts[0].op == "+":
        trigger = f"{_name(parts[0].lhs)} = {_negated(parts[0].rhs)}"
    return (f"normalize({_name(v)}) is NaN when its operand is zero (and 0 when |v|^2 "
            "overflows)", trigger)


def _divide(e: ir.Binary, env):
    den = e.rhs
    for x in _values(den, env):
        if positive_sum(x):
            continue
        if isinstance(x, ir.Binary) and x.op == "-":
            trigger = f"{_name(x.lhs)} == {_name(x.rhs)}"
        elif isinstance(x, ir.Intrinsic) and x.name == "length":
            trigger = f"{_name(x.args[0])} = 0"
        else:
            trigger = f"{_name(den)} = 0"
        return (f"division by {_name(den)}, which can be zero: 0/0 is NaN, x/0 is inf "
                "(0 on llvmpipe)", trigger)
    return None


def _pow(e: ir.Intrinsic, env):
    x, y = e.args
    ys = y.value if isinstance(y, ir.Splat) else y
    y_zero = not (isinstance(ys, ir.Literal) and float(ys.value) != 0)
    if y_zero:
        return (f"pow({_name(x)}, {_name(y)}) is NaN at pow(0, 0) (D3D's exp2(y * log2(x)))",
                f"{_name(x)} = 0 and {_name(y)} = 0")
    if from_dot(x):
        return (f"pow of the cosine {_name(x)}: rounding can push it past 1, and "
                f"pow(1 + 2^-23, {_name(y)}) grows with the exponent", f"{_name(x)} = 1 + 2^-23")
    return None


def _cosine(e: ir.Intrinsic, env):
    return (f"{e.name} of the cosine {_name(e.args[0])} is NaN once rounding pushes it past 1",
            f"{_name(e.args[0])} = 1 + 2^-23")


def _sqrt(e: ir.Intrinsic, env):
    return (f"sqrt({_name(e.args[0])}) is NaN when rounding makes it negative",
            f"{_name(e.args[0])} = -2^-24")


def _length(e: ir.Intrinsic, env):
    return None


def _hypot(e: ir.Intrinsic, env):
    # sqrt of a sum of squares overflows only past |t| ~ 1.8e19, like a length: not reported
    return None


_CHECKS = {"normalize": _normalize, "divide": _divide, "pow": _pow, "cosine": _cosine,
           "sqrt": _sqrt, "length": _length, "hypot": _hypot}
