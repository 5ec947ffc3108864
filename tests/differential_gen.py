"""Random typed HLSL functions for differential testing (tests/test_differential.py).

`generate_module(seed, count)` writes `count` functions `f0..fN` over one shared parameter list
(floats, vectors, matrices, ints, uints), two helpers with `out`/`inout` parameters, and a
`Batch` function that calls every `fK` into its own `out` parameter, so one compile (and one GL
program) evaluates them all.  The subset covered: scalar/vector/matrix arithmetic, comparisons,
`&&`/`||`/`!`, per-component and scalar ternaries, swizzles (reads, writes, literals), matrix
elements and multi-element matrix swizzle writes, mul/dot and the exact intrinsics, casts and
implicit int/uint/float mixes, integer division and remainder by non-zero constants, shifts,
if/else, for/while/do loops with break and continue, early return, out/inout calls.

Exactness invariant: every float value the program can compute is a multiple of 2**-q with
magnitude below M, and the generator tracks (M, q) per expression; an operation is only emitted
while M * 2**q < 2**24, so every float32 operation is exact and any two correct executors --
NumPy at float32 or float64, the GL driver (fused or not), the scalar interpreter -- must agree
bit for bit.  Locals keep (64, 2**-4): assignments are wrapped in `floor`/`clamp` when a value
could leave that range.  Integer arithmetic wraps identically everywhere, so it is unbounded,
and is clamped before it converts to float.  Inexact operations (division, sqrt, transcendental
intrinsics) are deliberately absent; the conformance suite covers them with ULP rules.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

import numpy as np

EXACT = 1 << 24  # float32 holds every integer below this exactly
VAR_M, VAR_Q = 64.0, 4  # the range a float local is kept in (see the module docstring)
INT_SAFE = 1 << 12  # ints are clamped to this before they convert to float

# The shared parameters: name -> (kind, shape, bound M, granularity q).
PARAMS = {
    "a": ("float", (), 4.0, 2), "b": ("float", (), 4.0, 2),
    "p": ("float", (2,), 4.0, 2), "v": ("float", (3,), 4.0, 2), "w": ("float", (4,), 4.0, 2),
    "m2": ("float", (2, 2), 2.0, 1), "m3": ("float", (3, 3), 2.0, 1),
    "m23": ("float", (2, 3), 2.0, 1),
    "i": ("int", (), 9, 0), "j": ("int", (), 9, 0), "iv": ("int", (3,), 9, 0),
    "u": ("uint", (), 20, 0), "uv": ("uint", (2,), 20, 0),
}
RETURN_TYPES = [("float", ()), ("float", (2,)), ("float", (3,)), ("float", (4,)),
                ("int", ()), ("int", (2,)), ("int", (3,)), ("uint", ()), ("uint", (2,)),
                ("bool", ()), ("bool", (3,)), ("float", (2, 2)), ("float", (3, 3))]
COMPONENTS = "xyzw"


def type_name(kind: str, shape: tuple[int, ...]) -> str:
    return kind + "x".join(str(n) for n in shape)


@dataclass
class E:
    """A generated expression: text, type, float bound M and granularity q (ints: q = 0)."""

    text: str
    kind: str
    shape: tuple[int, ...]
    m: float = 0.0
    q: int = 0


@dataclass
class Var:
    name: str
    kind: str
    shape: tuple[int, ...]
    m: float
    q: int
    writable: bool = True


def exact(m: float, q: int) -> bool:
    return m * (1 << q) < EXACT


@dataclass
class FunctionGen:
    rng: random.Random
    witness: bool = False  # only what glslang's HLSL front end translates correctly
    scope: list[Var] = field(default_factory=list)
    serial: int = 0
    loop_depth: int = 0

    # -- leaves ------------------------------------------------------------------------------

    def fresh(self, prefix: str) -> str:
        self.serial += 1
        return f"{prefix}{self.serial}"

    def literal(self, kind: str, shape: tuple[int, ...]) -> E:
        r = self.rng
        if kind == "float":
            vals = [r.randint(-16, 16) / 4 for _ in range(max(1, _count(shape)))]
            text = ", ".join(f"{x!r}" for x in vals)
            m = max(abs(x) for x in vals) + 0.25
            return E(f"({text})" if not shape else f"{type_name(kind, shape)}({text})",
                     kind, shape, m, 2)
        if kind == "bool":
            vals = [r.choice(["true", "false"]) for _ in range(max(1, _count(shape)))]
        elif kind == "int":
            vals = [str(r.randint(-9, 9)) for _ in range(max(1, _count(shape)))]
        else:
            vals = [f"{r.randint(0, 20)}u" for _ in range(max(1, _count(shape)))]
        text = ", ".join(vals)
        return E(f"({text})" if not shape else f"{type_name(kind, shape)}({text})", kind, shape,
                 20.0, 0)

    def leaf(self, kind: str, shape: tuple[int, ...]) -> E:
        r = self.rng
        same = [v for v in self.scope if v.kind == kind and v.shape == shape]
        wider = [v for v in self.scope if v.kind == kind and len(shape) <= 1
                 and len(v.shape) == 1 and v.shape[0] >= max(1, _count(shape))]
        pick = r.random()
        if same and pick < 0.55:
            v = r.choice(same)
            return E(v.name, kind, shape, v.m, v.q)
        if wider and pick < 0.85:
            v = r.choice(wider)
            n = max(1, _count(shape))
            comps = "".join(r.choice(COMPONENTS[:v.shape[0]]) for _ in range(n))
            return E(f"{v.name}.{comps}", kind, shape, v.m, v.q)
        if kind == "float" and len(shape) == 2:
            return self.literal(kind, shape)
        return self.literal(kind, shape)

    # -- expressions -------------------------------------------------------------------------

    def expr(self, kind: str, shape: tuple[int, ...], depth: int) -> E:
        if depth <= 0 or self.rng.random() < 0.2:
            return self.leaf(kind, shape)
        gen = {"float": self.float_expr, "int": self.int_expr, "uint": self.int_expr,
               "bool": self.bool_expr}[kind]
        for _ in range(4):
            e = gen(kind, shape, depth)
            if e is not None:
                return e
        return self.leaf(kind, shape)

    def pair(self, kind, shape, depth, *, select: bool = False) -> tuple[E, E]:
        """Operands of a component-wise operator: sometimes one is a scalar that splats."""
        a, b = self.expr(kind, shape, depth), self.expr(kind, shape, depth)
        if select and self.witness:
            return a, b  # glslang selects whole vectors when `?:` has a scalar operand
        if len(shape) == 1 and self.rng.random() < 0.3:
            scalar = self.expr(kind, (), depth)
            return (scalar, b) if self.rng.random() < 0.5 else (a, scalar)
        return a, b

    def float_expr(self, kind, shape, depth) -> E | None:
        r, d = self.rng, depth - 1
        tn = type_name(kind, shape)
        op = r.choice(["+", "-", "*", "neg", "abs", "floor", "ceil", "frac", "saturate",
                       "minmax", "clamp", "lerp", "half", "ternary", "vcond", "swizzle",
                       "construct", "convert", "dot", "mul", "element", "step", "round"])
        if op in ("+", "-", "*"):
            a, b = self.pair(kind, shape, d)
            if op == "*":
                m, q = a.m * b.m, a.q + b.q
            else:
                m, q = a.m + b.m, max(a.q, b.q)
            if len(shape) == 2 and (not a.shape or not b.shape):
                return None  # scalar * matrix is fine in HLSL; kept to matrix + matrix here
            if len(shape) == 2 and op == "*" and self.witness:
                return None  # glslang reads matrix `*` as a matrix product (HLSL: per element)
            return E(f"({a.text} {op} {b.text})", kind, shape, m, q) if exact(m, q) else None
        if op in ("abs", "floor", "ceil", "frac", "saturate", "round") and len(shape) == 2 \
                and self.witness:
            return None  # glslang + SPIRV-Cross emit e.g. roundEven(mat2): not GLSL
        if op in ("neg", "abs", "floor", "ceil", "frac", "saturate", "round"):
            a = self.expr(kind, shape, d)
            if op == "neg":
                return E(f"(-{a.text})", kind, shape, a.m, a.q)
            fn = {"frac": "frac", "saturate": "saturate"}.get(op, op)
            m = 1.0 if op in ("frac", "saturate") else a.m + 1
            q = 0 if op in ("floor", "ceil", "round") else a.q
            return E(f"{fn}({a.text})", kind, shape, m, q)
        if op in ("minmax", "clamp", "lerp") and len(shape) < 2:
            a, b = self.pair(kind, shape, d)
            if op == "minmax":
                fn = r.choice(["min", "max"])
                return E(f"{fn}({a.text}, {b.text})", kind, shape, max(a.m, b.m),
                         max(a.q, b.q))
            if op == "clamp":
                a = self.expr(kind, shape, d)
                lo = r.randint(-8, 4) / 2
                hi = lo + r.randint(0, 8) / 2
                return E(f"clamp({a.text}, {lo!r}, {hi!r})", kind, shape, max(a.m, abs(lo),
                                                                             abs(hi)), a.q)
            s = r.choice([0.0, 0.25, 0.5, 0.75, 1.0])
            m, q = 2 * (a.m + b.m) + 1, max(a.q, b.q) + 2
            if not exact(m * 4, q):
                return None
            return E(f"lerp({a.text}, {b.text}, {s!r})", kind, shape, m, q)
        if op == "half":
            a = self.expr(kind, shape, d)
            return E(f"({a.text} * 0.5)", kind, shape, a.m, a.q + 1) if exact(a.m, a.q + 1) \
                else None
        if op == "ternary":
            c = self.expr("bool", (), d)
            a, b = self.expr(kind, shape, d), self.expr(kind, shape, d)
            return E(f"({c.text} ? {a.text} : {b.text})", kind, shape, max(a.m, b.m),
                     max(a.q, b.q))
        if op == "vcond" and len(shape) == 1:
            # A vector condition selects per component; scalar operands splat to its shape.
            c = self.expr("bool", shape, d)
            a, b = self.pair(kind, shape, d, select=True)
            return E(f"({c.text} ? {a.text} : {b.text})", kind, shape, max(a.m, b.m),
                     max(a.q, b.q))
        if op == "swizzle" and len(shape) <= 1:
            n = r.randint(max(2, _count(shape)), 4)
            a = self.expr(kind, (n,), d)
            comps = "".join(r.choice(COMPONENTS[:n]) for _ in range(max(1, _count(shape))))
            return E(f"({a.text}).{comps}", kind, shape, a.m, a.q)
        if op == "construct" and len(shape) == 1 and shape[0] >= 2:
            parts, left = [], shape[0]
            while left:
                k = r.randint(1, min(left, 3))
                parts.append(self.expr(kind, () if k == 1 else (k,), d))
                left -= k
            return E(f"{tn}({', '.join(p.text for p in parts)})", kind, shape,
                     max(p.m for p in parts), max(p.q for p in parts))
        if op == "convert" and len(shape) <= 1:
            src = r.choice(["int", "uint"])
            a = self.expr(src, shape, d)
            lo = "0u" if src == "uint" else f"-{INT_SAFE}"
            hi = f"{INT_SAFE}u" if src == "uint" else str(INT_SAFE)
            text = f"clamp({a.text}, {lo}, {hi})"
            if r.random() < 0.5:
                return E(f"({tn}){text}", kind, shape, INT_SAFE, 0)
            return E(f"({text} + 0.0)", kind, shape, INT_SAFE + 1, 0)  # implicit int -> float
        if op == "dot" and shape == ():
            n = r.randint(2, 4)
            a, b = self.expr(kind, (n,), d), self.expr(kind, (n,), d)
            m, q = n * a.m * b.m, a.q + b.q
            return E(f"dot({a.text}, {b.text})", kind, shape, m, q) if exact(m, q) else None
        if op == "mul" and len(shape) == 1 and shape[0] in (2, 3):
            n = shape[0]
            mats = [name for name, (_k, s, _m, _q) in PARAMS.items()
                    if len(s) == 2 and n in s]
            mname = r.choice(mats)
            rows, cols = PARAMS[mname][1]
            mm, mq = PARAMS[mname][2], PARAMS[mname][3]
            if cols == n:  # mul(row vector, M): the vector has `rows` components
                x = self.expr(kind, (rows,), d)
                text, k = f"mul({x.text}, {mname})", rows
            elif rows == n:
                x = self.expr(kind, (cols,), d)
                text, k = f"mul({mname}, {x.text})", cols
            else:
                return None
            m, q = k * x.m * mm, x.q + mq
            return E(text, kind, shape, m, q) if exact(m, q) else None
        if op == "element" and shape == ():
            mname = r.choice(["m2", "m3", "m23"])
            rows, cols = PARAMS[mname][1]
            row, col = r.randrange(rows), r.randrange(cols)
            text = r.choice([f"{mname}._m{row}{col}", f"{mname}[{row}].{COMPONENTS[col]}",
                             f"{mname}[{row}][{col}]", f"{mname}._{row + 1}{col + 1}"])
            return E(text, kind, shape, PARAMS[mname][2], PARAMS[mname][3])
        if op == "step" and len(shape) <= 1:
            a, b = self.expr(kind, shape, d), self.expr(kind, shape, d)
            return E(f"step({a.text}, {b.text})", kind, shape, 1.0, 0)
        if len(shape) == 2:
            if op in ("ternary",):
                return None
            a = self.expr(kind, shape, d)
            return E(f"(-{a.text})", kind, shape, a.m, a.q)
        return None

    def int_expr(self, kind, shape, depth) -> E | None:
        r, d = self.rng, depth - 1
        tn = type_name(kind, shape)
        op = r.choice(["+", "-", "*", "/", "%", "&", "|", "^", "<<", ">>", "~", "neg", "abs",
                       "minmax", "clamp", "ftoi", "mix", "ternary", "vcond", "swizzle",
                       "construct", "sign"])
        if op in ("+", "-", "*", "&", "|", "^"):
            a, b = self.pair(kind, shape, d)
            return E(f"({a.text} {op} {b.text})", kind, shape)
        if op in ("/", "%"):
            if kind == "int" and self.witness:
                return None  # SPIRV-Cross emits GLSL `%`/`/`, undefined for negative operands
            a = self.expr(kind, shape, d)
            k = r.choice([1, 2, 3, 5, 7]) * (r.choice([1, -1]) if kind == "int" else 1)
            lit = f"{k}u" if kind == "uint" else f"({k})"
            return E(f"({a.text} {op} {lit})", kind, shape)
        if op in ("<<", ">>"):
            a = self.expr(kind, shape, d)
            return E(f"({a.text} {op} {r.randint(0, 31)})", kind, shape)
        if op in ("~", "neg"):
            if op == "neg" and kind == "uint" and self.witness:
                return None  # glslang turns `-(x / 7u)` into `x / 4294967289u`
            a = self.expr(kind, shape, d)
            return E(f"({'~' if op == '~' else '-'}{a.text})", kind, shape)
        if op == "abs" and kind == "int":
            return E(f"abs({self.expr(kind, shape, d).text})", kind, shape)
        if op == "minmax":
            a, b = self.pair(kind, shape, d)
            return E(f"{r.choice(['min', 'max'])}({a.text}, {b.text})", kind, shape)
        if op == "clamp":
            a = self.expr(kind, shape, d)
            lo = r.randint(0 if kind == "uint" else -9, 5)
            hi = lo + r.randint(0, 9)
            sfx = "u" if kind == "uint" else ""
            return E(f"clamp({a.text}, {lo}{sfx}, {hi}{sfx})", kind, shape)
        if op == "ftoi":
            # Truncation toward zero; the float is non-negative for uint, where D3D saturates
            # and GLSL leaves a negative operand undefined (the conformance suite covers that).
            f = self.expr("float", shape, d)
            if kind == "uint":
                return E(f"({tn})abs({f.text})", kind, shape)
            return E(f"({tn}){f.text}", kind, shape)
        if op == "mix":  # an implicit int <-> uint conversion inside an operator
            other = "uint" if kind == "int" else "int"
            a, b = self.expr(kind, shape, d), self.expr(other, shape, d)
            return E(f"({tn})({a.text} + {b.text})", kind, shape)
        if op == "ternary":
            c = self.expr("bool", (), d)
            a, b = self.expr(kind, shape, d), self.expr(kind, shape, d)
            return E(f"({c.text} ? {a.text} : {b.text})", kind, shape)
        if op == "vcond" and shape:
            c = self.expr("bool", shape, d)
            a, b = self.pair(kind, shape, d, select=True)
            return E(f"({c.text} ? {a.text} : {b.text})", kind, shape)
        if op == "swizzle":
            n = r.randint(max(2, _count(shape)), 4)
            a = self.expr(kind, (n,), d)
            comps = "".join(r.choice(COMPONENTS[:n]) for _ in range(max(1, _count(shape))))
            return E(f"({a.text}).{comps}", kind, shape)
        if op == "construct" and shape and shape[0] >= 2:
            parts = [self.expr(kind, (), d) for _ in range(shape[0])]
            return E(f"{tn}({', '.join(p.text for p in parts)})", kind, shape)
        if op == "sign" and kind == "int":
            # HLSL's sign returns int; the cast is a no-op for us but glslang types sign(float)
            # as float and then rejects `~sign(x)` (a witness bug, reported in the docs).
            return E(f"({tn})sign({self.expr('float', shape, d).text})", kind, shape)
        return None

    def bool_expr(self, kind, shape, depth) -> E | None:
        r, d = self.rng, depth - 1
        op = r.choice(["cmp", "cmp", "not", "andor", "anyall", "ternary"])
        if op == "cmp":
            src = r.choice(["float", "float", "int", "uint"])
            a, b = self.pair(src, shape, d)
            rel = r.choice(["<", ">", "<=", ">=", "==", "!="])
            if self.witness:
                # glslang folds comparisons of constant vectors wrongly (`uint3(4u, 3u, 15u) >=
                # 9u` to all false): a zero times a parameter keeps them run-time values.
                a.text = f"({a.text} + {_ZERO_TERM[src]})"
            return E(f"({a.text} {rel} {b.text})", kind, shape)
        if op == "not":
            return E(f"(!{self.expr(kind, shape, d).text})", kind, shape)
        if op == "andor":
            if shape and self.witness:
                return None  # glslang's `&&`/`||` on bool vectors returns the left operand
            a, b = self.expr(kind, shape, d), self.expr(kind, shape, d)
            return E(f"({a.text} {r.choice(['&&', '||'])} {b.text})", kind, shape)
        if op == "anyall" and shape == () and not self.witness:
            # (glslang folds `any(uint3(10u, 5u, 3u) > uint3(12u, 1u, 18u))` to false.)
            n = r.randint(2, 4)
            return E(f"{r.choice(['any', 'all'])}({self.expr('bool', (n,), d).text})", kind,
                     shape)
        if op == "ternary" and shape == ():
            c, a, b = (self.expr(kind, shape, d) for _ in range(3))
            return E(f"({c.text} ? {a.text} : {b.text})", kind, shape)
        return None

    # -- statements --------------------------------------------------------------------------

    def fit(self, e: E, var: Var) -> str:
        """`e` wrapped so its value stays within the target local's (M, q)."""
        text = e.text
        if e.kind != "float":
            return text
        if len(e.shape) == 2 and self.witness and (e.q > var.q or e.m > var.m):
            return self.leaf(e.kind, e.shape).text  # glslang has no floor/clamp of matrices
        if e.q > var.q:
            text = f"floor({text})"
        if e.m > var.m:
            text = f"clamp({text}, {-var.m!r}, {var.m!r})"
        return text

    def declare(self, out: list[str], pad: str) -> Var:
        r = self.rng
        kind, shape = r.choice(RETURN_TYPES)
        var = Var(self.fresh("l"), kind, shape, VAR_M if kind == "float" else 0, VAR_Q)
        e = self.expr(kind, shape, 3)
        out.append(f"{pad}{type_name(kind, shape)} {var.name} = {self.fit(e, var)};")
        self.scope.append(var)
        return var

    def statements(self, out: list[str], pad: str, budget: int, ret) -> None:
        r = self.rng
        for _ in range(budget):
            writable = [v for v in self.scope if v.writable]
            pick = r.random()
            if pick < 0.2 or not writable:
                self.declare(out, pad)
            elif pick < 0.45:
                self.assign(r.choice(writable), out, pad)
            elif pick < 0.6:
                c = self.expr("bool", (), 2)
                out.append(f"{pad}if ({c.text}) {{")
                self.block(out, pad, r.randint(1, 3), ret)
                if r.random() < 0.5:
                    out.append(f"{pad}}} else {{")
                    self.block(out, pad, r.randint(1, 2), ret)
                out.append(f"{pad}}}")
            elif pick < 0.75 and self.loop_depth < 2:
                self.loop(out, pad, ret)
            elif pick < 0.85:
                self.call(out, pad)
            elif pick < 0.9:
                c = self.expr("bool", (), 2)
                out.append(f"{pad}if ({c.text}) return {self.fit(self.expr(*ret, 2), _RET)};")
            elif self.loop_depth and pick < 0.97:
                c = self.expr("bool", (), 2)
                out.append(f"{pad}if ({c.text}) {r.choice(['break', 'continue'])};")
            else:
                self.assign(r.choice(writable), out, pad)

    def block(self, out, pad, budget, ret) -> None:
        mark = len(self.scope)
        self.statements(out, pad + "    ", budget, ret)
        del self.scope[mark:]

    def assign(self, var: Var, out: list[str], pad: str) -> None:
        r = self.rng
        if len(var.shape) == 1 and r.random() < 0.5:
            n = var.shape[0]
            k = r.randint(1, n)
            comps = "".join(r.sample(COMPONENTS[:n], k))  # an l-value swizzle never repeats
            sub = Var(f"{var.name}.{comps}", var.kind, () if k == 1 else (k,), var.m, var.q)
            e = self.expr(sub.kind, sub.shape, 3)
            out.append(f"{pad}{sub.name} = {self.fit(e, sub)};")
            return
        if len(var.shape) == 2 and r.random() < 0.6:
            rows, cols = var.shape
            cells = r.sample([(i, j) for i in range(rows) for j in range(cols)],
                             r.randint(1, min(4, rows * cols)))
            name = "".join(f"_m{i}{j}" for i, j in cells)
            shape = () if len(cells) == 1 else (len(cells),)
            sub = Var(f"{var.name}.{name}", var.kind, shape, var.m, var.q)
            out.append(f"{pad}{sub.name} = {self.fit(self.expr(var.kind, shape, 3), sub)};")
            return
        if var.kind in ("int", "uint") and r.random() < 0.5:
            op = r.choice(["+=", "-=", "*=", "&=", "|=", "^="])
            out.append(f"{pad}{var.name} {op} {self.expr(var.kind, var.shape, 2).text};")
            return
        if var.kind in ("int", "uint") and not var.shape and r.random() < 0.3:
            out.append(f"{pad}{var.name}{r.choice(['++', '--'])};")
            return
        out.append(f"{pad}{var.name} = {self.fit(self.expr(var.kind, var.shape, 3), var)};")

    def loop(self, out: list[str], pad: str, ret) -> None:
        r = self.rng
        counter = self.fresh("k")
        trips = r.randint(0, 4)
        style = r.choice(["for", "while", "do"])
        if style == "for":
            out.append(f"{pad}for (int {counter} = 0; {counter} < {trips}; {counter}++) {{")
        else:
            out.append(f"{pad}int {counter} = 0;")
            out.append(f"{pad}{'while (' + counter + ' < ' + str(trips) + ')' if style == 'while' else 'do'} {{")  # noqa: E501
            out.append(f"{pad}    {counter}++;")  # first, so `continue` cannot skip it
        self.scope.append(Var(counter, "int", (), 0, 0, writable=False))
        self.loop_depth += 1
        self.block(out, pad, r.randint(1, 4), ret)
        self.loop_depth -= 1
        out.append(f"{pad}}} while ({counter} < {trips});" if style == "do" else f"{pad}}}")
        if style == "for":
            self.scope.pop()

    def call(self, out: list[str], pad: str) -> None:
        r = self.rng
        y, z = self.fresh("o"), self.fresh("z")
        x = self.expr("float", (3,), 2)
        n = self.expr("int", (), 2)
        vec4 = [v for v in self.scope if v.writable and v.kind == "float" and v.shape == (4,)]
        if vec4 and r.random() < 0.5:
            t = r.choice(vec4).name  # out and inout arguments through swizzle l-values
            out.append(f"{pad}{r.choice(['h0', 'h1'])}({self.fit(x, _ARG)}, {n.text}, "
                       f"{t}.wzy, {t}.x);")
            return
        out.append(f"{pad}float3 {y};")
        out.append(f"{pad}float {z} = {self.fit(self.expr('float', (), 2), _ARG)};")
        out.append(f"{pad}{r.choice(['h0', 'h1'])}({self.fit(x, _ARG)}, {n.text}, {y}, {z});")
        self.scope += [Var(y, "float", (3,), VAR_M, VAR_Q), Var(z, "float", (), VAR_M, VAR_Q)]


_ZERO_TERM = {"float": "0.0 * a", "int": "0 * i", "uint": "0u * u"}
_RET = Var("<return>", "float", (), VAR_M, VAR_Q)
_ARG = Var("<argument>", "float", (), 16.0, 2)


def _count(shape: tuple[int, ...]) -> int:
    n = 1
    for s in shape:
        n *= s
    return n if shape else 1


def _params(g: FunctionGen) -> list[Var]:
    return [Var(name, k, s, float(m), q, writable=False) for name, (k, s, m, q) in PARAMS.items()]


HELPERS = """\
void h0(float3 x, int n, out float3 y, inout float z) {
    y = floor(x * 0.5);
    if (n > 0) { z = clamp(z + x.y, -64.0, 64.0); return; }
    z = -z;
}

void h1(float3 x, int n, out float3 y, inout float z) {
    y = x.zxy;
    for (int t = 0; t < 3; t++) { if (t == n) break; y[t] = z; }
    z = frac(z) + (float)clamp(n, -8, 8);
}
"""


def generate_function(rng: random.Random, index: int,
                      witness: bool = False) -> tuple[str, str, tuple[int, ...]]:
    """(source, return kind, return shape) of function f<index>."""
    g = FunctionGen(rng, witness)
    g.scope = _params(g)
    kind, shape = rng.choice(RETURN_TYPES)
    ret = (kind, shape)
    lines: list[str] = []
    g.statements(lines, "    ", rng.randint(2, 6), ret)
    final = g.expr(kind, shape, 3)
    lines.append(f"    return {g.fit(final, _RET)};")
    params = ", ".join(f"{type_name(k, s)} {name}" for name, (k, s, _m, _q) in PARAMS.items())
    src = f"{type_name(kind, shape)} f{index}({params}) {{\n" + "\n".join(lines) + "\n}\n"
    return src, kind, shape


def generate_module(seed: int, count: int, witness: bool = False
                    ) -> tuple[str, list[str], list[tuple[str, tuple]]]:
    """(whole source, each function's source, each function's return type); `witness`
    leaves out what glslang mistranslates (each such gap is named where it is skipped)."""
    rng = random.Random(seed)
    funcs, types = [], []
    for k in range(count):
        src, kind, shape = generate_function(rng, k, witness)
        funcs.append(src)
        types.append((kind, shape))
    args = ", ".join(PARAMS)
    params = ", ".join(f"{type_name(k, s)} {name}" for name, (k, s, _m, _q) in PARAMS.items())
    outs = ", ".join(f"out {type_name(k, s)} r{n}" for n, (k, s) in enumerate(types))
    body = "\n".join(f"    r{n} = f{n}({args});" for n in range(count))
    batch = f"void Batch({params}, {outs}) {{\n{body}\n}}\n"
    return HELPERS + "\n" + "\n".join(funcs) + "\n" + batch, funcs, types


def inputs(seed: int, lanes: int) -> dict[str, np.ndarray]:
    """Lane inputs inside each parameter's (M, q): multiples of 2**-q, |x| <= M."""
    rng = np.random.default_rng(seed)
    out = {}
    for name, (kind, shape, m, q) in PARAMS.items():
        size = (lanes,) + shape
        if kind == "float":
            steps = int(m * (1 << q))
            out[name] = rng.integers(-steps, steps + 1, size=size) / float(1 << q)
        elif kind == "int":
            out[name] = rng.integers(-m, m + 1, size=size).astype(np.int32)
        else:
            out[name] = rng.integers(0, m + 1, size=size).astype(np.uint32)
    return out
