"""Conditional inclusion: the #if family and its integer-expression evaluator.

Stage: part of `hlslc.preprocess`; `Conditionals` is a mixin of the driver
(`hlslc.preprocess._Preprocessor`).  Invariants:

* An #if expression is evaluated as C does: `defined X` / `defined(X)` first (before and
  again after macro expansion), then 64-bit integer arithmetic with C's signed/unsigned
  rules; a name left over is 0 (`true` is 1).  Division by zero is an error only where it is
  evaluated, not in a branch that `&&`, `||` or `?:` skips.
* Inside a skipped block nothing is evaluated, and an #elif after a kept branch is not
  evaluated either, so errors there are not reported (as in C).
* Nesting of the expression is capped by MAX_EXPR_NESTING; every error carries the span of
  the offending token, or of the directive when there is none.
"""

from __future__ import annotations

import re

from hlslc.preprocess.lex import EMPTY, ID, NUM, PUNCT, STR, WS, File, Tok, pp_tokens, span_of
from hlslc.record import Record
from hlslc.source import Span

MAX_EXPR_NESTING = 64  # far above a real shader's, and cheap to reach

_BINARY = {"||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7, "<=": 7,
           ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10}
_INT_LITERAL = re.compile(r"(0[xX][0-9a-fA-F]+|0[bB][01]+|0[0-7]*|[1-9][0-9]*)([uUlL]*)")
_M64 = (1 << 64) - 1


def _wrap(v: int, unsigned: bool) -> int:
    v &= _M64
    if not unsigned and v >= 1 << 63:
        v -= 1 << 64
    return v


class Cond(Record, frozen=False):
    kind: str  # 'if', 'ifdef', 'ifndef' -- for the "unterminated" message
    span: Span
    parent_active: bool
    taking: bool  # the current branch is being kept
    taken: bool  # some branch was kept
    seen_else: bool = False


class ExprError(Exception):
    def __init__(self, message: str, tok: Tok | None) -> None:
        super().__init__(message)
        self.tok = tok


class Conditionals:
    """The driver's conditional half: #if / #ifdef / #ifndef / #elif / #else / #endif.

    The driver keeps one `Cond` per open #if of the file being read and decides, from them,
    whether a line is kept; this evaluates the conditions (reading the driver's `macros`,
    expanding through `MacroExpansion`) and reports to the driver's `diags`.
    """

    def _conditional(self, f, name, rest, eol, dspan, conds) -> None:
        if not conds:
            self.diags.error(f"#{name} without #if", dspan)
            return
        c = conds[-1]
        if name == "endif":
            conds.pop()
            return
        if c.seen_else:
            self.diags.error(f"#{name} after #else", dspan)
            return
        if name == "else":
            c.seen_else = True
            c.taking = not c.taken
            c.taken = True
            return
        if c.taken or not c.parent_active:
            c.taking = False  # an #elif after a kept branch is not even evaluated
            return
        c.taking = self._condition(f, "elif", rest, eol, dspan)
        c.taken = c.taking

    def _condition(self, f: File, kind: str, rest: int, eol: int, dspan: Span) -> bool:
        toks = [t for t in pp_tokens(f.clean, rest, eol) if t.kind != WS]
        if kind in ("ifdef", "ifndef"):
            if not toks or toks[0].kind != ID:
                self.diags.error(f"macro name missing after #{kind}", dspan)
                return False
            return (toks[0].text in self.macros) == (kind == "ifdef")
        if not toks:
            self.diags.error(f"#{kind} with no expression", dspan)
            return False
        try:
            toks = self._replace_defined(f, toks)
            self.in_condition = True
            try:
                toks = [t for t in self._expand(f, toks, None, 0) if t.kind != WS]
            finally:
                self.in_condition = False
            toks = self._replace_defined(f, toks)  # 'defined' that a macro produced
            value = _Eval(toks).run()
        except ExprError as exc:
            self.diags.error(str(exc), span_of(f, exc.tok) if exc.tok else dspan)
            return False
        return value != 0

    def _replace_defined(self, f: File, toks: list[Tok]) -> list[Tok]:
        out: list[Tok] = []
        i = 0
        while i < len(toks):
            t = toks[i]
            if t.kind != ID or t.text != "defined":
                out.append(t)
                i += 1
                continue
            j = i + 1
            paren = j < len(toks) and toks[j].text == "("
            if paren:
                j += 1
            if j >= len(toks) or toks[j].kind != ID:
                raise ExprError("macro name missing after 'defined'", t)
            value = "1" if toks[j].text in self.macros else "0"
            if paren:
                j += 1
                if j >= len(toks) or toks[j].text != ")":
                    raise ExprError("missing ')' after 'defined'", t)
            out.append(Tok(value, NUM, t.origin, EMPTY))
            i = j + 1
        return out


class _Eval:
    """C integer arithmetic on 64-bit values, `live` false in a branch && / || / ?: skips
    (where division by zero is no error, as in C)."""

    def __init__(self, toks: list[Tok]) -> None:
        self.toks = toks
        self.i = 0
        self.depth = 0

    def run(self) -> int:
        value, _ = self.cond(True)
        if self.i < len(self.toks):
            t = self.toks[self.i]
            raise ExprError(f"unexpected '{t.text}' in preprocessor expression", t)
        return value

    def peek(self) -> Tok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def expect(self, text: str) -> None:
        t = self.peek()
        if t is None or t.text != text:
            raise ExprError(f"expected '{text}' in preprocessor expression",
                             t or (self.toks[-1] if self.toks else None))
        self.i += 1

    def cond(self, live: bool) -> tuple[int, bool]:
        c = self.binary(1, live)
        t = self.peek()
        if t is None or t.text != "?":
            return c
        self.i += 1
        a = self.cond(live and c[0] != 0)
        self.expect(":")
        b = self.cond(live and c[0] == 0)
        unsigned = a[1] or b[1]
        return _wrap(a[0] if c[0] else b[0], unsigned), unsigned

    def binary(self, min_prec: int, live: bool) -> tuple[int, bool]:
        lhs = self.unary(live)
        while True:
            t = self.peek()
            prec = _BINARY.get(t.text, 0) if t is not None and t.kind == PUNCT else 0
            if prec < min_prec:
                return lhs
            self.i += 1
            op = t.text  # type: ignore[union-attr]
            if op == "&&":
                rhs = self.binary(prec + 1, live and lhs[0] != 0)
                lhs = (int(lhs[0] != 0 and rhs[0] != 0), False)
            elif op == "||":
                rhs = self.binary(prec + 1, live and lhs[0] == 0)
                lhs = (int(lhs[0] != 0 or rhs[0] != 0), False)
            else:
                rhs = self.binary(prec + 1, live)
                lhs = self.arith(op, lhs, rhs, live, t)  # type: ignore[arg-type]

    @staticmethod
    def arith(op: str, lhs, rhs, live: bool, tok: Tok) -> tuple[int, bool]:
        if op in ("<<", ">>"):
            value, unsigned = lhs
            count = rhs[0]
            if count < 0 or count >= 64:  # undefined in C; never a huge Python shift
                shifted = -1 if op == ">>" and value < 0 else 0
            else:
                shifted = value << count if op == "<<" else value >> count
            return _wrap(shifted, unsigned), unsigned
        unsigned = lhs[1] or rhs[1]
        a, b = _wrap(lhs[0], unsigned), _wrap(rhs[0], unsigned)
        if op in ("==", "!=", "<", ">", "<=", ">="):
            result = {"==": a == b, "!=": a != b, "<": a < b, ">": a > b, "<=": a <= b,
                      ">=": a >= b}[op]
            return int(result), False
        if op in ("/", "%"):
            if b == 0:
                if live:
                    raise ExprError("division by zero in preprocessor expression", tok)
                return 0, unsigned
            q = abs(a) // abs(b)
            if (a < 0) != (b < 0):
                q = -q
            return _wrap(q if op == "/" else a - b * q, unsigned), unsigned
        value = {"+": a + b, "-": a - b, "*": a * b, "&": a & b, "|": a | b, "^": a ^ b}[op]
        return _wrap(value, unsigned), unsigned

    def unary(self, live: bool) -> tuple[int, bool]:
        t = self.peek()
        if t is None:
            raise ExprError("expected a value in preprocessor expression",
                             self.toks[-1] if self.toks else None)
        self.i += 1
        if t.kind == PUNCT and t.text in ("+", "-", "~", "!", "("):
            self.depth += 1
            if self.depth > MAX_EXPR_NESTING:
                raise ExprError(f"preprocessor expression nested more than "
                                 f"{MAX_EXPR_NESTING} deep", t)
            if t.text == "(":
                value = self.cond(live)
                self.expect(")")
            else:
                v, u = self.unary(live)
                value = {"+": (v, u), "-": (_wrap(-v, u), u), "~": (_wrap(~v, u), u),
                         "!": (int(v == 0), False)}[t.text]
            self.depth -= 1
            return value
        if t.kind == NUM:
            return self.number(t)
        if t.kind == ID:
            return (1 if t.text == "true" else 0), False  # unknown names are 0, as in C
        if t.kind == STR and t.text.startswith("'") and len(t.text) == 3:
            return ord(t.text[1]), False
        raise ExprError(f"invalid token '{t.text}' in preprocessor expression", t)

    @staticmethod
    def number(t: Tok) -> tuple[int, bool]:
        m = _INT_LITERAL.fullmatch(t.text)
        if m is None or len(m.group(2)) > 3:
            raise ExprError(f"invalid integer constant '{t.text}' in preprocessor expression",
                             t)
        digits = m.group(1)
        if digits[:2] in ("0x", "0X"):
            value = int(digits[2:], 16)
        elif digits[:2] in ("0b", "0B"):
            value = int(digits[2:], 2)
        elif len(digits) > 1 and digits[0] == "0":
            value = int(digits, 8)
        else:
            value = int(digits)
        if value > _M64:
            raise ExprError(f"integer constant '{t.text}' is too large", t)
        unsigned = "u" in m.group(2).lower() or value >= 1 << 63
        return value, unsigned
