"""Macros: #define / #undef, and expansion by Prosser's hide-set algorithm (as in C).

Stage: part of `hlslc.preprocess`; `MacroExpansion` is a mixin of the driver
(`hlslc.preprocess._Preprocessor`), whose state it reads and updates.  Invariants:

* A token's hide set names the macros whose expansion made it; a name in its own token's
  hide set is not expanded again, so recursion stops where C says it does.  Equal hide sets
  are shared (`_hide`): expansions make the same few sets over and over.
* A token a macro body produced has the invocation's Span as its origin (`NAME` .. `)` when
  the call is on one line); a token from an argument keeps its own place, with
  `expanded_from` pointing at the invocation.
* Expansion is bounded: argument nesting by MAX_MACRO_NESTING, and all the tokens and
  characters it makes (an invocation costs one token even when it expands to nothing) by
  MAX_EXPANDED_TOKENS and MAX_EXPANDED_CHARS, charged *before* they are made.  Passing a
  limit is a fatal error at the outermost macro the user wrote.
* An identical redefinition is allowed and keeps the first definition; a different one warns
  and replaces it.  Every change to `macros` bumps `macro_version` (the driver's cached
  "any macro name" regex depends on it).
"""

from __future__ import annotations

from hlslc.diagnostics import Label
from hlslc.preprocess.lex import (
    EMPTY,
    ID,
    NUM,
    OTHER,
    PLACEMARKER,
    PUNCT,
    STR,
    TOKEN,
    WS,
    File,
    Tok,
    pp_tokens,
    span_of,
)
from hlslc.record import Record
from hlslc.source import Span

# Each limit is far above what a real shader needs and low enough that hitting it takes a
# fraction of a second.
MAX_EXPANDED_TOKENS = 300_000
MAX_EXPANDED_CHARS = 16 * 1024 * 1024
MAX_MACRO_NESTING = 100
# Predefined object-like macros whose replacement depends on where they are used; each is
# defined (with an empty body) before the command line, so `#ifdef __LINE__` holds and a
# user's own #define replaces it.
DYNAMIC_MACROS = ("__LINE__", "__FILE__")


def _stringize(arg: list[Tok]) -> str:
    parts: list[str] = []
    for t in arg:
        if t.kind == WS:
            if parts and parts[-1] != " ":
                parts.append(" ")
        elif t.kind == STR:
            parts.append(t.text.replace("\\", "\\\\").replace('"', '\\"'))
        else:
            parts.append(t.text)
    return '"' + "".join(parts).strip() + '"'


class Macro(Record, frozen=False):
    name: str
    params: tuple[str, ...] | None  # None: object-like
    variadic: bool
    body: list[Tok]  # whitespace runs normalised to one ' '
    span: Span
    simple: bool  # no '#' / '##' and no parameters: substitution is a plain copy
    chars: int  # total length of the body's tokens

    def same_as(self, other: Macro) -> bool:
        return (self.params == other.params and self.variadic == other.variadic
                and [t.text for t in self.body] == [t.text for t in other.body])


class MacroExpansion:
    """The driver's macro half: #define / #undef, and expansion with its limits.

    Reads and updates the driver's `diags`, `macros`, `macro_version`, `hide_sets`,
    `expanded_tokens`, `expanded_chars` and `outer`; calls its `where()`.
    """

    def _expand(self, f: File, toks: list[Tok], feed, depth: int) -> list[Tok]:
        """Fully macro-expand `toks` (and, at the top level, lines `feed` supplies)."""
        if depth > MAX_MACRO_NESTING:
            raise self.diags.fatal(f"macro arguments nested more than {MAX_MACRO_NESTING} deep",
                                   self.where())
        stack = toks[::-1]
        out: list[Tok] = []
        macros = self.macros
        while stack:
            t = stack.pop()
            m = macros.get(t.text) if t.kind == ID else None
            if m is None or t.text in t.hide:
                out.append(t)
                if t.text == "defined" and self.in_condition and m is None:
                    self._keep_defined_operand(stack, out)
                continue
            if self.dynamic.get(t.text) is m:
                out.append(self._dynamic_token(f, t))
                continue
            if depth == 0 and type(t.origin) is int:
                self.outer = (t.text, f.span(t.origin, len(t.text)))
            if m.params is None:
                inv = span_of(f, t)
                stack.extend(reversed(self._subst(f, m, None, inv, self._hide(t.hide, m.name),
                                                  depth)))
                continue
            skipped: list[Tok] = []
            while True:
                if not stack and feed is not None:
                    stack.extend(reversed(feed()))
                if stack and stack[-1].kind == WS:
                    skipped.append(stack.pop())
                    continue
                break
            if not stack or stack[-1].text != "(":
                out.append(t)  # a function-like macro's name without '(' is just a name
                out.extend(skipped)
                continue
            stack.pop()
            args, rparen = self._collect_args(f, t, m, stack, feed)
            if args is None:
                continue
            inv = span_of(f, t)
            if type(t.origin) is int and type(rparen.origin) is int:
                a, b = f.to_src(t.origin), f.to_src(rparen.origin)
                if "\n" not in f.source.text[a:b]:
                    inv = Span.at_offset(f.vfile, a, b + 1 - a)
            hide = self._hide(t.hide & rparen.hide, m.name)
            stack.extend(reversed(self._subst(f, m, args, inv, hide, depth)))
        return out

    def _keep_defined_operand(self, stack: list[Tok], out: list[Tok]) -> None:
        """In an #if, the name after `defined` (or inside its parentheses) is not expanded,
        also when a macro's replacement produced the `defined` (`#define A defined(B)`, as
        FXC, DXC and GCC read it)."""
        while stack and stack[-1].kind == WS:
            out.append(stack.pop())
        if stack and stack[-1].text == "(":
            out.append(stack.pop())
            while stack and stack[-1].kind == WS:
                out.append(stack.pop())
        if stack and stack[-1].kind == ID:
            out.append(stack.pop())

    def _dynamic_token(self, f: File, t: Tok) -> Tok:
        """`__LINE__`: the line of the use (for a use inside a macro, the invocation's);
        `__FILE__`: its file's name, as a string literal."""
        span = span_of(f, t)
        if t.text == "__LINE__":
            return Tok(str(span.line), NUM, span, t.hide)
        name = span.file.path.replace("\\", "\\\\").replace('"', '\\"')
        return Tok(f'"{name}"', STR, span, t.hide)

    def _hide(self, hide: frozenset[str], name: str) -> frozenset[str]:
        """hide | {name}, shared: expansions make the same few sets over and over."""
        key = (hide, name)
        result = self.hide_sets.get(key)
        if result is None:
            result = self.hide_sets[key] = hide | {name}
        return result

    def _collect_args(self, f: File, name: Tok, m: Macro, stack: list[Tok], feed):
        assert m.params is not None
        nparams = len(m.params)
        args: list[list[Tok]] = [[]]
        level = 0
        while True:
            if not stack and feed is not None:
                stack.extend(reversed(feed()))
            if not stack:
                self.diags.error(f"unterminated argument list invoking macro '{m.name}'",
                                 span_of(f, name))
                return None, None
            t = stack.pop()
            if t.kind == PUNCT:
                if t.text == "(":
                    level += 1
                elif t.text == ")":
                    if level == 0:
                        break
                    level -= 1
                elif (t.text == "," and level == 0
                      and not (m.variadic and len(args) == nparams)):
                    args.append([])
                    continue
            args[-1].append(t)
        for i, arg in enumerate(args):
            while arg and arg[-1].kind == WS:
                arg.pop()
            j = 0
            while j < len(arg) and arg[j].kind == WS:
                j += 1
            args[i] = arg[j:]
        if nparams == 0 and len(args) == 1 and not args[0]:
            args = []
        if m.variadic and len(args) == nparams - 1:
            args.append([])
        if len(args) != nparams:
            plural = "argument" if nparams == 1 else "arguments"
            self.diags.error(f"macro '{m.name}' takes {nparams} {plural}, {len(args)} given",
                             span_of(f, name))
            return None, None
        return args, t

    def _count(self, toks: list[Tok], chars: int = -1) -> None:
        # Every invocation costs one token even when its replacement is empty.
        self._charge(len(toks) + 1, chars if chars >= 0 else sum(len(t.text) for t in toks))

    def _charge(self, tokens: int, chars: int) -> None:
        """Account for tokens about to be made; fails before making them past a limit."""
        self.expanded_tokens += tokens
        self.expanded_chars += chars
        if (self.expanded_tokens > MAX_EXPANDED_TOKENS
                or self.expanded_chars > MAX_EXPANDED_CHARS):
            name, span = self.outer or ("?", self.where())
            what = (f"{MAX_EXPANDED_TOKENS} tokens" if self.expanded_tokens > MAX_EXPANDED_TOKENS
                    else f"{MAX_EXPANDED_CHARS // (1024 * 1024)} MB")
            raise self.diags.fatal(f"expansion of macro '{name}' exceeds the limit of {what}",
                                   span)

    def _subst(self, f: File, m: Macro, args: list[list[Tok]] | None, inv: Span,
               hide: frozenset[str], depth: int) -> list[Tok]:
        """The replacement list of one invocation, before rescanning."""
        if m.simple:
            res = [Tok(b.text, b.kind, inv, hide) for b in m.body]
            self._count(res, m.chars)
            return res
        params = m.params or ()
        body = m.body
        expanded: dict[int, list[Tok]] = {}
        sizes: dict[int, int] = {}  # characters per argument (key -1-i: expanded argument i)
        charged = [0]
        out: list[Tok] = []
        n = len(body)

        def next_solid(i: int) -> int:
            while i < n and body[i].kind == WS:
                i += 1
            return i

        def arg_tokens(idx: int, raw: bool) -> list[Tok]:
            assert args is not None
            key = idx if raw else -1 - idx
            if key not in sizes:
                if not raw:
                    expanded[idx] = self._expand(f, args[idx], None, depth + 1)
                src = args[idx] if raw else expanded[idx]
                sizes[key] = sum(len(t.text) for t in src)
            src = args[idx] if raw else expanded[idx]
            self._charge(len(src), sizes[key])
            unions: dict[frozenset[str], frozenset[str]] = {}
            res = []
            for t in src:
                o = t.origin
                if type(o) is int:
                    line, col = f.vfile.location(f.to_src(o))
                    o = Span(f.vfile, line, col, max(1, len(t.text)), inv)
                h = unions.get(t.hide)
                if h is None:
                    h = unions[t.hide] = t.hide | hide
                res.append(Tok(t.text, t.kind, o, h))
            charged[0] += len(res)
            return res

        def operand(i: int) -> tuple[list[Tok], int]:
            """The token(s) body[i] stands for next to '##' (raw argument, or itself)."""
            b = body[i]
            if b.kind == ID and b.text in params:
                return arg_tokens(params.index(b.text), True) or [PLACEMARKER], i + 1
            if b.text == "#" and b.kind == PUNCT and m.params is not None:
                j = next_solid(i + 1)
                assert args is not None
                s = _stringize(args[params.index(body[j].text)])
                self._charge(0, len(s))
                return [Tok(s, STR, inv, hide)], j + 1
            return [Tok(b.text, b.kind, inv, hide)], i + 1

        i = 0
        while i < n:
            b = body[i]
            if b.kind == PUNCT and b.text == "##":
                while out and out[-1].kind == WS:
                    out.pop()
                lhs = out.pop() if out else PLACEMARKER
                rhs, i = operand(next_solid(i + 1))
                out.append(self._paste(f, lhs, rhs[0], inv, hide))
                out.extend(rhs[1:])
                continue
            j = next_solid(i + 1)
            before_paste = j < n and body[j].kind == PUNCT and body[j].text == "##"
            if b.kind == ID and b.text in params:
                idx = params.index(b.text)
                if before_paste:
                    out.extend(arg_tokens(idx, True) or [PLACEMARKER])
                else:
                    out.extend(arg_tokens(idx, False))
                i += 1
            elif b.kind == PUNCT and b.text == "#" and m.params is not None:
                toks, i = operand(i)
                out.extend(toks)
            else:
                out.append(Tok(b.text, b.kind, inv, hide))
                i += 1
        res = [t for t in out if t is not PLACEMARKER]
        self._charge(len(res) - charged[0] + 1, m.chars)  # arguments were charged already
        return res

    def _paste(self, f: File, lhs: Tok, rhs: Tok, inv: Span, hide: frozenset[str]) -> Tok:
        if lhs is PLACEMARKER:
            return rhs
        if rhs is PLACEMARKER:
            return lhs
        text = lhs.text + rhs.text
        self._charge(0, len(text))
        m = TOKEN.match(text)
        if m is None or m.end() != len(text) or m.lastgroup in (WS, OTHER):
            self.diags.error(f"pasting '{lhs.text}' and '{rhs.text}' does not give a valid "
                             "preprocessing token", inv)
        return Tok(text, m.lastgroup if m else OTHER, inv, hide)  # type: ignore[arg-type]

    def _define(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        toks = pp_tokens(f.clean, rest, eol)
        i = 0
        while i < len(toks) and toks[i].kind == WS:
            i += 1
        if i >= len(toks) or toks[i].kind != ID:
            where = span_of(f, toks[i]) if i < len(toks) else dspan
            self.diags.error("macro name missing" if i >= len(toks)
                             else "macro name must be an identifier", where)
            return
        name_tok = toks[i]
        name = name_tok.text
        nspan = span_of(f, name_tok)
        if name == "defined":
            self.diags.error("'defined' cannot be used as a macro name", nspan)
            return
        i += 1
        params: tuple[str, ...] | None = None
        variadic = False
        if i < len(toks) and toks[i].text == "(":  # '(' right after the name: function-like
            i += 1
            names: list[str] = []
            expect_name = True
            while True:
                while i < len(toks) and toks[i].kind == WS:
                    i += 1
                t = toks[i] if i < len(toks) else None
                if t is not None and t.text == ")" and (not expect_name or not names):
                    i += 1
                    break
                if expect_name and t is not None and t.kind == ID and t.text not in names:
                    names.append(t.text)
                elif expect_name and t is not None and t.text == "...":
                    names.append("__VA_ARGS__")
                    variadic = True
                elif not expect_name and t is not None and t.text == "," and not variadic:
                    pass
                else:
                    bad = "duplicate macro parameter" if (
                        t is not None and t.kind == ID and t.text in names
                    ) else "invalid macro parameter list"
                    self.diags.error(bad, span_of(f, t) if t else nspan)
                    return
                expect_name = not expect_name
                i += 1
            params = tuple(names)
        body: list[Tok] = []
        for t in toks[i:]:
            if t.kind == WS:
                if body and body[-1].kind != WS:
                    body.append(Tok(" ", WS, 0, EMPTY))
            else:
                body.append(t)
        if body and body[-1].kind == WS:
            body.pop()
        solid = [t for t in body if t.kind != WS]
        if solid and (solid[0].text == "##" or solid[-1].text == "##"):
            bad = solid[0] if solid[0].text == "##" else solid[-1]
            self.diags.error("'##' cannot appear at either end of a macro expansion",
                             span_of(f, bad))
            return
        if params is not None:
            for k, t in enumerate(solid):
                if t.kind == PUNCT and t.text == "#" and (
                        k + 1 >= len(solid) or solid[k + 1].text not in params):
                    self.diags.error("'#' is not followed by a macro parameter",
                                     span_of(f, t))
                    return
        simple = params is None and not any(t.text == "##" for t in solid)
        macro = Macro(name, params, variadic, body, nspan, simple,
                       sum(len(t.text) for t in body))
        old = self.macros.get(name)
        if old is not None and old.same_as(macro):
            return  # an identical redefinition is allowed; the first stays "the" definition
        if old is not None:
            self.diags.warning(f"'{name}' macro redefined", nspan,
                               labels=[Label(old.span, "previous definition is here")])
        self.macros[name] = macro
        self.macro_version += 1

    def _undef(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        toks = [t for t in pp_tokens(f.clean, rest, eol) if t.kind != WS]
        if not toks or toks[0].kind != ID:
            self.diags.error("macro name missing after #undef", dspan)
            return
        if self.macros.pop(toks[0].text, None) is not None:
            self.macro_version += 1
