"""The preprocessor: HLSL source -> one flat text for the parser, plus an exact origin map.

Stage: first of the pipeline.  Input is the main `SourceFile` and the -D/-U/-I options; output
is `Preprocessed(text, origin, includes)`.  Invariants:

* Every offset of `text` maps, through `origin`, to a file/line/column the user wrote.  Text
  copied from a file maps character by character (inside includes and after `#line` too).
  Text a macro body produced maps to the invocation (`NAME` .. `)`); a token that came from a
  macro *argument* keeps its own place, with `expanded_from` pointing at the invocation.
* Lines stay aligned: comments become blanks of the same width (newlines kept), a directive
  line becomes an empty line, a skipped block keeps only its newlines.  So, apart from text
  inserted by an #include, output line N is source line N, and copied text keeps its column.
  (C says a comment is "one space"; blanks of the same width are the same whitespace to the
  parser and keep the map linear.)  Only a multi-line comment inside a directive line and a
  backslash-newline join lines; the swallowed newlines are put back at the end of that line.
* `#pragma pack_matrix(row_major|column_major)` comes out as exactly that line, where it was;
  `#pragma once` is honoured; other pragmas are dropped with a note.
* Hostile input cannot run away: include depth, expansion tokens and characters, argument
  nesting, `#if` expression nesting and the output size are all capped, and each cap is an
  error with a position.  An #include outside the including file's folder, the main file's
  folder, the -I folders and the working directory is refused before the file is opened.

Why hand-written and not `pcpp` (evaluated, installed in the venv): pcpp took ~30 ms for a
300-line file (the whole front end may take 20 ms), reports origins only as `#line` markers
(lines, no columns, nothing for macro text), opens whatever path an #include names, and has no
bound on expansion: a 21-level doubling macro chain ran for over a minute.  Adding limits and a
column-exact map to it would mean rewriting its core.  This one works on lines and regexes:
text without macro names is copied as whole slices, and only lines that use a macro are
tokenized and expanded (Prosser's hide-set algorithm, as in the C standard).
"""

from __future__ import annotations

import bisect
import os
import re

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.record import Record
from hlslc.source import OriginMap, SourceFile, Span

# Limits.  Each is far above what a real shader needs and low enough that hitting it takes a
# fraction of a second.
MAX_OUTPUT_CHARS = 16 * 1024 * 1024
MAX_EXPANDED_TOKENS = 300_000
MAX_EXPANDED_CHARS = 16 * 1024 * 1024
MAX_MACRO_NESTING = 100
MAX_INCLUDE_DEPTH = 64
MAX_INCLUDE_BYTES = 16 * 1024 * 1024
MAX_EXPR_NESTING = 64


class Preprocessed(Record, frozen=False):
    text: str
    origin: OriginMap
    includes: list[str]  # display paths of the files read by #include, in order, once each


def preprocess(source: SourceFile, *, defines: dict[str, str | None], undefines: list[str],
               include_dirs: list[str], allow_any_include: bool, cwd: str,
               diags: Diagnostics) -> Preprocessed:
    pp = _Preprocessor(diags, include_dirs, allow_any_include, cwd)
    try:
        pp.command_line(defines, undefines)
        pp.run_main(source)
    except RecursionError:
        # A backstop: every nesting has its own cap, but the caps add up inside includes.
        raise diags.fatal("input nests too deeply for the preprocessor", pp.where()) from None
    return Preprocessed("".join(pp.out), pp.origin, pp.includes)


# --- lexical layer -------------------------------------------------------------------------------

# What the comment pass must see: splices, comments, and literals (so '//' in a string stays).
_LEX = re.compile(r"""\\\n|//(?:[^\n\\]|\\(?s:.))*|/\*|"(?:[^"\\\n]|\\(?s:.))*"?"""
                  r"""|'(?:[^'\\\n]|\\(?s:.))*'?""")
_DIRECTIVE_LINE = re.compile(r"^[ \t\f\v]*#", re.M)
_DIRECTIVE_HEAD = re.compile(r"[ \t\f\v]*#[ \t\f\v]*([A-Za-z_]\w*|\d+)?", re.A)
_IDENT = re.compile(r"[A-Za-z_]\w*", re.A)
_TOKEN = re.compile(r"""
    (?P<ws>[ \t\f\v\r\n]+)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<num>\.?\d(?:[eEpP][+-]|[\w.])*)
  | (?P<str>"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*')
  | (?P<punct>\.\.\.|<<=|>>=|\#\#|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||::|[-+*/%&|^]=
              |[-+*/%&|^~!=<>?:;,.()\[\]{}\#])
  | (?P<other>.)""", re.X | re.A | re.S)
# Rarely needed: compiled on first use (re keeps them), not by every process at import.
_DIRECTIVE_AT = r"[ \t\f\v]*#"
_GUARD_OPEN = r"\s*#[ \t]*ifndef[ \t]+([A-Za-z_]\w*)[ \t]*\n"  # re.A
_COND_DIRECTIVE = r"^[ \t]*#[ \t]*(ifdef|ifndef|if|elif|else|endif)\b"  # re.M
_PASTE_CHARS = frozenset("+-*/%&|^<>=!#.:")
_EMPTY: frozenset[str] = frozenset()

WS, ID, NUM, STR, PUNCT, OTHER = "ws", "id", "num", "str", "punct", "other"


class _Tok:
    """One preprocessing token.  `origin` is an offset into the current file's cleaned text
    (a token the user wrote there) or a Span (a token an expansion made)."""

    __slots__ = ("text", "kind", "origin", "hide")

    def __init__(self, text: str, kind: str, origin: int | Span, hide: frozenset[str]) -> None:
        self.text = text
        self.kind = kind
        self.origin = origin
        self.hide = hide


_PLACEMARKER = _Tok("", OTHER, -1, _EMPTY)  # an empty argument next to '##'


def _lex(text: str, start: int, end: int) -> list[_Tok]:
    return [_Tok(m.group(), m.lastgroup, m.start(), _EMPTY)  # type: ignore[arg-type]
            for m in _TOKEN.finditer(text, start, end)]


class _PresumedFile(SourceFile):
    """The file as `#line` renames and renumbers it; the caret still shows the physical line."""

    __slots__ = ("_base", "_delta")

    def __init__(self, base: SourceFile, path: str, delta: int) -> None:
        super().__init__(path, base.text)
        self._base = base
        self._delta = delta

    def line_starts(self) -> list[int]:
        return self._base.line_starts()

    def line_text(self, line: int) -> str:
        return self._base.line_text(line - self._delta)

    def location(self, offset: int) -> tuple[int, int]:
        line, col = self._base.location(offset)
        return line + self._delta, col


class _File:
    """One file being preprocessed: its cleaned text and the map cleaned -> source offsets."""

    def __init__(self, source: SourceFile, key: str, folder: str, diags: Diagnostics) -> None:
        self.source = source
        self.vfile: SourceFile = source  # changes at #line
        self.key = key  # realpath (or a stand-in for text that is not a file)
        self.folder = folder
        self.clean, self.cstarts, self.sstarts = _clean(source, diags)
        self._guard: str | None | bool = False  # False: not computed yet

    def to_src(self, off: int) -> int:
        if self.cstarts is None:
            return off
        i = bisect.bisect_right(self.cstarts, off) - 1
        return self.sstarts[i] + (off - self.cstarts[i])

    def span(self, off: int, length: int = 1) -> Span:
        return Span.at_offset(self.vfile, self.to_src(off), length)

    def guard(self) -> str | None:
        """The include-guard macro when the whole file is one `#ifndef G ... #endif`."""
        if self._guard is False:
            self._guard = _guard_macro(self.clean)
        return self._guard  # type: ignore[return-value]


def _clean(source: SourceFile, diags: Diagnostics) -> tuple[str, list[int] | None, list | None]:
    """Blank comments and remove backslash-newlines; returns the text and the offset map
    (None when identity, the usual case)."""
    text = source.text
    if "/" not in text and "\\" not in text:
        return text, None, None
    parts: list[str] = []
    cstarts, sstarts = [0], [0]
    length = 0  # length of the cleaned text so far
    pending = 0  # newlines swallowed on the current logical line, owed at its end
    pos = 0

    def piece(src: int) -> None:
        if cstarts[-1] == length:
            sstarts[-1] = src
        else:
            cstarts.append(length)
            sstarts.append(src)

    def verbatim(end: int) -> None:
        nonlocal length, pending, pos
        if pending:
            nl = text.find("\n", pos, end)
            if nl >= 0:
                parts.append(text[pos:nl + 1] + "\n" * pending)
                length += nl + 1 - pos + pending
                pending = 0
                pos = nl + 1
                piece(pos)
        parts.append(text[pos:end])
        length += end - pos
        pos = end

    while True:
        # search(), not finditer(): scanning must restart after a block comment's end.
        m = _LEX.search(text, pos)
        if m is None:
            break
        start, tok = m.start(), m.group()
        verbatim(start)
        if tok == "\\\n":
            pending += 1
            pos = m.end()
            piece(pos)
            continue
        if tok == "/*":
            close = text.find("*/", start + 2)
            if close < 0:
                raise diags.fatal("unterminated /* comment", Span.at_offset(source, start, 2))
            end = close + 2
        elif tok[0] == "/":
            end = m.end()
        else:  # a string or character literal: kept as written
            verbatim(m.end())
            continue
        body = text[start:end]
        newlines = body.count("\n")
        if not newlines:
            parts.append(" " * len(body))
            length += len(body)
        elif tok == "/*" and not re.compile(_DIRECTIVE_AT).match(
                text, text.rfind("\n", 0, start) + 1):
            # Outside a directive a newline is just whitespace: keep them, lines stay aligned.
            parts.append("\n".join(" " * len(s) for s in body.split("\n")))
            length += len(body)
        else:
            # Inside a directive the comment must not end the line: one blank, newlines owed.
            parts.append(" ")
            length += 1
            pending += newlines
            piece(end)
        pos = end
    verbatim(len(text))
    if pending:
        parts.append("\n" * pending)
    if len(cstarts) == 1:
        return "".join(parts), None, None
    return "".join(parts), cstarts, sstarts


def _guard_macro(clean: str) -> str | None:
    m = re.compile(_GUARD_OPEN, re.A).match(clean)
    if m is None:
        return None
    depth = 0
    for d in re.compile(_COND_DIRECTIVE, re.M).finditer(clean):
        kind = d.group(1)
        if kind.startswith("if"):
            depth += 1
        elif kind == "endif":
            depth -= 1
            if depth == 0:
                eol = clean.find("\n", d.end())
                return m.group(1) if eol < 0 or not clean[eol:].strip() else None
        elif depth == 1:
            return None  # an #else/#elif of the guard itself
    return None


def _could_paste(left: str, right: str) -> bool:
    """Would writing `left` and `right` side by side lex as something else?"""
    a, b = left[-1], right[0]
    if (a.isalnum() or a == "_") and (b.isalnum() or b in "_."):
        return True
    return a in _PASTE_CHARS and b in _PASTE_CHARS


def _stringize(arg: list[_Tok]) -> str:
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


class _Macro(Record, frozen=False):
    name: str
    params: tuple[str, ...] | None  # None: object-like
    variadic: bool
    body: list[_Tok]  # whitespace runs normalised to one ' '
    span: Span
    simple: bool  # no '#' / '##' and no parameters: substitution is a plain copy
    chars: int  # total length of the body's tokens

    def same_as(self, other: _Macro) -> bool:
        return (self.params == other.params and self.variadic == other.variadic
                and [t.text for t in self.body] == [t.text for t in other.body])


class _Cond(Record, frozen=False):
    kind: str  # 'if', 'ifdef', 'ifndef' -- for the "unterminated" message
    span: Span
    parent_active: bool
    taking: bool  # the current branch is being kept
    taken: bool  # some branch was kept
    seen_else: bool = False


class _ExprError(Exception):
    def __init__(self, message: str, tok: _Tok | None) -> None:
        super().__init__(message)
        self.tok = tok


# --- the preprocessor --------------------------------------------------------------------------


class _Preprocessor:
    def __init__(self, diags: Diagnostics, include_dirs: list[str], allow_any: bool,
                 cwd: str) -> None:
        self.diags = diags
        self.cwd = os.path.abspath(cwd)
        self.include_dirs = list(include_dirs)
        self.allow_any = allow_any
        self.roots = [os.path.realpath(self.cwd)]
        for d in include_dirs:
            self.roots.append(os.path.realpath(os.path.join(self.cwd, d)))
        self.macros: dict[str, _Macro] = {}
        self.out: list[str] = []
        self.length = 0
        self.origin = OriginMap()
        self.includes: list[str] = []
        self.stack: list[_File] = []
        self.once: set[str] = set()
        self.cache: dict[str, _File] = {}
        self.expanded_tokens = 0
        self.macro_version = 0  # bumped by every change to `macros`
        self._finder_version = -1
        self._finder: re.Pattern[str] | None = None
        self.hide_sets: dict[tuple[frozenset[str], str], frozenset[str]] = {}
        self.expanded_chars = 0
        self.outer: tuple[str, Span] | None = None  # the macro the user wrote, for limits
        self._where: tuple[_File, int] | None = None
        # The last segment added to `origin`: (file, out_end, src_end) of a copy, or a Span.
        self._last: tuple[SourceFile, int, int] | Span | None = None

    # --- driving ---------------------------------------------------------------------------

    def command_line(self, defines: dict[str, str | None], undefines: list[str]) -> None:
        """-D and -U act as #define / #undef lines of a file named '<command line>'."""
        if not defines and not undefines:
            return
        lines = []
        for name, value in defines.items():
            value = "1" if value is None else value.replace("\n", " ")
            lines.append(f"#define {name} {value}\n")
        lines.extend(f"#undef {name}\n" for name in undefines)
        self._run(_File(SourceFile("<command line>", "".join(lines)), "<command line>",
                        self.cwd, self.diags))
        self.out, self.length, self.origin, self._last = [], 0, OriginMap(), None

    def run_main(self, source: SourceFile) -> None:
        path = os.path.join(self.cwd, source.path)
        if os.path.isfile(path):
            key, folder = os.path.realpath(path), os.path.dirname(os.path.abspath(path))
        else:
            key, folder = f"<{source.path}>", self.cwd
        self.roots.append(os.path.realpath(folder))
        main = _File(source, key, folder, self.diags)
        self._run(main)
        if not self.out or not self.out[-1].endswith("\n"):
            self._copy_text(main, len(main.clean), "\n")

    def where(self) -> Span | None:
        if self._where is None:
            return None
        f, off = self._where
        return f.span(min(off, len(f.clean)))

    def _run(self, f: _File) -> None:
        """Preprocess one whole file into the output."""
        self.stack.append(f)
        text = f.clean
        conds: list[_Cond] = []
        pos = 0
        for m in _DIRECTIVE_LINE.finditer(text):
            if m.start() < pos:
                continue  # a line already consumed as part of a macro call's arguments
            active = not conds or (conds[-1].parent_active and conds[-1].taking)
            if active:
                pos = self._text(f, pos, m.start())
            else:
                self._blank(f, pos, m.start())
            eol = text.find("\n", m.end())
            if eol < 0:
                eol = len(text)
            if pos > m.start():  # arguments ran onto this line; it is no directive any more
                continue
            self._where = (f, m.start())
            self._directive(f, m.start(), eol, conds, active)
            pos = eol
        active = not conds or (conds[-1].parent_active and conds[-1].taking)
        if active:
            self._text(f, pos, len(text))
        else:
            self._blank(f, pos, len(text))
        for c in conds:
            self.diags.error(f"unterminated #{c.kind} (missing #endif)", c.span)
        self.stack.pop()

    # --- output ----------------------------------------------------------------------------

    def _append(self, text: str) -> None:
        self.out.append(text)
        self.length += len(text)
        if self.length > MAX_OUTPUT_CHARS:
            raise self.diags.fatal(
                f"preprocessed output exceeds {MAX_OUTPUT_CHARS // (1024 * 1024)} MB",
                self.where())

    def _copy(self, f: _File, a: int, b: int) -> None:
        """Copy cleaned text [a, b) of `f`, mapping every character to its source offset."""
        if a >= b:
            return
        if f.cstarts is None:
            self._segment(f, a)
            self._append(f.clean[a:b])
            self._last = (f.vfile, self.length, a + (b - a))
            return
        i = bisect.bisect_right(f.cstarts, a) - 1
        while a < b:
            end = f.cstarts[i + 1] if i + 1 < len(f.cstarts) else b
            end = min(end, b)
            src = f.sstarts[i] + (a - f.cstarts[i])
            self._segment(f, src)
            self._append(f.clean[a:end])
            self._last = (f.vfile, self.length, src + (end - a))
            a = end
            i += 1

    def _copy_text(self, f: _File, a: int, text: str) -> None:
        """Emit `text` (whitespace) mapped from cleaned offset `a` on."""
        self._segment(f, f.to_src(a))
        self._append(text)
        self._last = None

    def _segment(self, f: _File, src: int) -> None:
        if self._last != (f.vfile, self.length, src):
            self.origin.add_copied(self.length, f.vfile, src)

    def _expanded(self, text: str, span: Span) -> None:
        if self._last is not span:
            self.origin.add_expanded(self.length, span)
        self._append(text)
        self._last = span

    def _blank(self, f: _File, a: int, b: int) -> None:
        """A skipped block: only its newlines come out."""
        n = f.clean.count("\n", a, b)
        if n:
            self._copy_text(f, a, "\n" * n)

    # --- text lines ------------------------------------------------------------------------

    def _text(self, f: _File, a: int, b: int) -> int:
        """Copy or expand the non-directive lines [a, b); returns where it stopped (past b when
        a macro call's arguments ran over the following lines)."""
        if a >= b:
            return a
        text = f.clean
        names = self.macros.keys()
        if not names or names.isdisjoint(_IDENT.findall(text, a, b)):
            self._copy(f, a, b)
            return b
        finder = self._macro_finder()
        i = a
        while i < b:
            if finder is not None:
                m = finder.search(text, i, b)
                if m is None:
                    self._copy(f, i, b)
                    return b
                ls = max(i, text.rfind("\n", i, m.start()) + 1)
                self._copy(f, i, ls)
                e = text.find("\n", m.end(), b)
                i = self._expand_line(f, ls, b if e < 0 else e + 1)
                continue
            e = text.find("\n", i, b)
            e = b if e < 0 else e + 1
            if names.isdisjoint(_IDENT.findall(text, i, e)):
                self._copy(f, i, e)
                i = e
            else:
                i = self._expand_line(f, i, e)
        return i

    def _macro_finder(self) -> re.Pattern[str] | None:
        """A regex for "any defined macro name", rebuilt only when the set changed; None (scan
        line by line) when there are too many names for one alternation to pay off."""
        if self._finder_version != self.macro_version:
            self._finder_version = self.macro_version
            names = self.macros.keys()
            self._finder = (re.compile(r"\b(?:" + "|".join(names) + r")\b", re.A)
                            if len(names) <= 64 else None)
        return self._finder

    def _expand_line(self, f: _File, a: int, e: int) -> int:
        text = f.clean
        self._where = (f, a)
        end = e

        def feed() -> list[_Tok]:
            # A call's arguments (or its '(') may be on the next lines, up to a directive.
            nonlocal end
            if end >= len(text) or re.compile(_DIRECTIVE_AT).match(text, end):
                return []
            nl = text.find("\n", end)
            nxt = len(text) if nl < 0 else nl + 1
            toks = _lex(text, end, nxt)
            end = nxt
            return toks

        toks = self._expand(f, _lex(text, a, e), feed, 0)
        self._emit(f, toks)
        # Newlines inside a call's arguments are gone; put them back to keep lines aligned.
        extra = text.count("\n", a, end) - sum(t.text.count("\n") for t in toks
                                                if t.kind == WS and type(t.origin) is int)
        if extra > 0:
            self._copy_text(f, end, "\n" * extra)
        return end

    def _emit(self, f: _File, toks: list[_Tok]) -> None:
        run_a = run_b = -1
        prev: _Tok | None = None
        for t in toks:
            o = t.origin
            contiguous = type(o) is int and o == run_b
            if (not contiguous and prev is not None and prev.kind != WS and t.kind != WS
                    and t.text and _could_paste(prev.text, t.text)):
                if run_b > run_a:
                    self._copy(f, run_a, run_b)
                    run_a = run_b = -1
                span = o if type(o) is not int else prev.origin
                if type(span) is int:
                    self._copy_text(f, span, " ")
                else:
                    self._expanded(" ", span)  # type: ignore[arg-type]
            if type(o) is int:
                if o != run_b:
                    if run_b > run_a:
                        self._copy(f, run_a, run_b)
                    run_a = o
                run_b = o + len(t.text)
            else:
                if run_b > run_a:
                    self._copy(f, run_a, run_b)
                    run_a = run_b = -1
                if t.text:
                    self._expanded(t.text, o)  # type: ignore[arg-type]
            if t.text:
                prev = t
        if run_b > run_a:
            self._copy(f, run_a, run_b)

    # --- macro expansion -------------------------------------------------------------------

    def _span_of(self, f: _File, t: _Tok) -> Span:
        if type(t.origin) is int:
            return f.span(t.origin, len(t.text))
        return t.origin  # type: ignore[return-value]

    def _expand(self, f: _File, toks: list[_Tok], feed, depth: int) -> list[_Tok]:
        """Fully macro-expand `toks` (and, at the top level, lines `feed` supplies)."""
        if depth > MAX_MACRO_NESTING:
            raise self.diags.fatal(f"macro arguments nested more than {MAX_MACRO_NESTING} deep",
                                   self.where())
        stack = toks[::-1]
        out: list[_Tok] = []
        macros = self.macros
        while stack:
            t = stack.pop()
            m = macros.get(t.text) if t.kind == ID else None
            if m is None or t.text in t.hide:
                out.append(t)
                continue
            if depth == 0 and type(t.origin) is int:
                self.outer = (t.text, f.span(t.origin, len(t.text)))
            if m.params is None:
                inv = self._span_of(f, t)
                stack.extend(reversed(self._subst(f, m, None, inv, self._hide(t.hide, m.name),
                                                  depth)))
                continue
            skipped: list[_Tok] = []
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
            inv = self._span_of(f, t)
            if type(t.origin) is int and type(rparen.origin) is int:
                a, b = f.to_src(t.origin), f.to_src(rparen.origin)
                if "\n" not in f.source.text[a:b]:
                    inv = Span.at_offset(f.vfile, a, b + 1 - a)
            hide = self._hide(t.hide & rparen.hide, m.name)
            stack.extend(reversed(self._subst(f, m, args, inv, hide, depth)))
        return out

    def _hide(self, hide: frozenset[str], name: str) -> frozenset[str]:
        """hide | {name}, shared: expansions make the same few sets over and over."""
        key = (hide, name)
        result = self.hide_sets.get(key)
        if result is None:
            result = self.hide_sets[key] = hide | {name}
        return result

    def _collect_args(self, f: _File, name: _Tok, m: _Macro, stack: list[_Tok], feed):
        assert m.params is not None
        nparams = len(m.params)
        args: list[list[_Tok]] = [[]]
        level = 0
        while True:
            if not stack and feed is not None:
                stack.extend(reversed(feed()))
            if not stack:
                self.diags.error(f"unterminated argument list invoking macro '{m.name}'",
                                 self._span_of(f, name))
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
                             self._span_of(f, name))
            return None, None
        return args, t

    def _count(self, toks: list[_Tok], chars: int = -1) -> None:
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

    def _subst(self, f: _File, m: _Macro, args: list[list[_Tok]] | None, inv: Span,
               hide: frozenset[str], depth: int) -> list[_Tok]:
        """The replacement list of one invocation, before rescanning."""
        if m.simple:
            res = [_Tok(b.text, b.kind, inv, hide) for b in m.body]
            self._count(res, m.chars)
            return res
        params = m.params or ()
        body = m.body
        expanded: dict[int, list[_Tok]] = {}
        sizes: dict[int, int] = {}  # characters per argument (key -1-i: expanded argument i)
        charged = [0]
        out: list[_Tok] = []
        n = len(body)

        def next_solid(i: int) -> int:
            while i < n and body[i].kind == WS:
                i += 1
            return i

        def arg_tokens(idx: int, raw: bool) -> list[_Tok]:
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
                res.append(_Tok(t.text, t.kind, o, h))
            charged[0] += len(res)
            return res

        def operand(i: int) -> tuple[list[_Tok], int]:
            """The token(s) body[i] stands for next to '##' (raw argument, or itself)."""
            b = body[i]
            if b.kind == ID and b.text in params:
                return arg_tokens(params.index(b.text), True) or [_PLACEMARKER], i + 1
            if b.text == "#" and b.kind == PUNCT and m.params is not None:
                j = next_solid(i + 1)
                assert args is not None
                s = _stringize(args[params.index(body[j].text)])
                self._charge(0, len(s))
                return [_Tok(s, STR, inv, hide)], j + 1
            return [_Tok(b.text, b.kind, inv, hide)], i + 1

        i = 0
        while i < n:
            b = body[i]
            if b.kind == PUNCT and b.text == "##":
                while out and out[-1].kind == WS:
                    out.pop()
                lhs = out.pop() if out else _PLACEMARKER
                rhs, i = operand(next_solid(i + 1))
                out.append(self._paste(f, lhs, rhs[0], inv, hide))
                out.extend(rhs[1:])
                continue
            j = next_solid(i + 1)
            before_paste = j < n and body[j].kind == PUNCT and body[j].text == "##"
            if b.kind == ID and b.text in params:
                idx = params.index(b.text)
                if before_paste:
                    out.extend(arg_tokens(idx, True) or [_PLACEMARKER])
                else:
                    out.extend(arg_tokens(idx, False))
                i += 1
            elif b.kind == PUNCT and b.text == "#" and m.params is not None:
                toks, i = operand(i)
                out.extend(toks)
            else:
                out.append(_Tok(b.text, b.kind, inv, hide))
                i += 1
        res = [t for t in out if t is not _PLACEMARKER]
        self._charge(len(res) - charged[0] + 1, m.chars)  # arguments were charged already
        return res

    def _paste(self, f: _File, lhs: _Tok, rhs: _Tok, inv: Span, hide: frozenset[str]) -> _Tok:
        if lhs is _PLACEMARKER:
            return rhs
        if rhs is _PLACEMARKER:
            return lhs
        text = lhs.text + rhs.text
        self._charge(0, len(text))
        m = _TOKEN.match(text)
        if m is None or m.end() != len(text) or m.lastgroup in (WS, OTHER):
            self.diags.error(f"pasting '{lhs.text}' and '{rhs.text}' does not give a valid "
                             "preprocessing token", inv)
        return _Tok(text, m.lastgroup if m else OTHER, inv, hide)  # type: ignore[arg-type]

    # --- directives ------------------------------------------------------------------------

    def _directive(self, f: _File, ls: int, eol: int, conds: list[_Cond], active: bool) -> None:
        text = f.clean
        head = _DIRECTIVE_HEAD.match(text, ls, eol)
        assert head is not None
        name = head.group(1)
        name_at = head.start(1) if name else head.end()
        rest = head.end()
        dspan = f.span(name_at, len(name) if name else 1)
        if name in ("if", "ifdef", "ifndef"):
            if not active:
                conds.append(_Cond(name, dspan, False, False, True))
                return
            value = self._condition(f, name, rest, eol, dspan)
            conds.append(_Cond(name, dspan, True, value, value))
            return
        if name in ("elif", "else", "endif"):
            self._conditional(f, name, rest, eol, dspan, conds)
            return
        if not active:
            return
        if name is None:
            if text[rest:eol].strip():
                self.diags.error("invalid preprocessing directive", dspan)
            return  # the null directive '#'
        handler = _HANDLERS.get(name)
        if handler is None and name.isdigit():
            self._line(f, name_at, eol, dspan)
        elif handler is None:
            self.diags.error(f"invalid preprocessing directive '#{name}'", dspan)
        else:
            handler(self, f, ls, rest, eol, dspan)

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

    def _condition(self, f: _File, kind: str, rest: int, eol: int, dspan: Span) -> bool:
        toks = [t for t in _lex(f.clean, rest, eol) if t.kind != WS]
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
            toks = [t for t in self._expand(f, toks, None, 0) if t.kind != WS]
            toks = self._replace_defined(f, toks)  # 'defined' that a macro produced
            value = _Eval(toks).run()
        except _ExprError as exc:
            self.diags.error(str(exc), self._span_of(f, exc.tok) if exc.tok else dspan)
            return False
        return value != 0

    def _replace_defined(self, f: _File, toks: list[_Tok]) -> list[_Tok]:
        out: list[_Tok] = []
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
                raise _ExprError("macro name missing after 'defined'", t)
            value = "1" if toks[j].text in self.macros else "0"
            if paren:
                j += 1
                if j >= len(toks) or toks[j].text != ")":
                    raise _ExprError("missing ')' after 'defined'", t)
            out.append(_Tok(value, NUM, t.origin, _EMPTY))
            i = j + 1
        return out

    def _define(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        toks = _lex(f.clean, rest, eol)
        i = 0
        while i < len(toks) and toks[i].kind == WS:
            i += 1
        if i >= len(toks) or toks[i].kind != ID:
            where = self._span_of(f, toks[i]) if i < len(toks) else dspan
            self.diags.error("macro name missing" if i >= len(toks)
                             else "macro name must be an identifier", where)
            return
        name_tok = toks[i]
        name = name_tok.text
        nspan = self._span_of(f, name_tok)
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
                    self.diags.error(bad, self._span_of(f, t) if t else nspan)
                    return
                expect_name = not expect_name
                i += 1
            params = tuple(names)
        body: list[_Tok] = []
        for t in toks[i:]:
            if t.kind == WS:
                if body and body[-1].kind != WS:
                    body.append(_Tok(" ", WS, 0, _EMPTY))
            else:
                body.append(t)
        if body and body[-1].kind == WS:
            body.pop()
        solid = [t for t in body if t.kind != WS]
        if solid and (solid[0].text == "##" or solid[-1].text == "##"):
            bad = solid[0] if solid[0].text == "##" else solid[-1]
            self.diags.error("'##' cannot appear at either end of a macro expansion",
                             self._span_of(f, bad))
            return
        if params is not None:
            for k, t in enumerate(solid):
                if t.kind == PUNCT and t.text == "#" and (
                        k + 1 >= len(solid) or solid[k + 1].text not in params):
                    self.diags.error("'#' is not followed by a macro parameter",
                                     self._span_of(f, t))
                    return
        simple = params is None and not any(t.text == "##" for t in solid)
        macro = _Macro(name, params, variadic, body, nspan, simple,
                       sum(len(t.text) for t in body))
        old = self.macros.get(name)
        if old is not None and old.same_as(macro):
            return  # an identical redefinition is allowed; the first stays "the" definition
        if old is not None:
            from hlslc.diagnostics import Label

            self.diags.warning(f"'{name}' macro redefined", nspan,
                               labels=[Label(old.span, "previous definition is here")])
        self.macros[name] = macro
        self.macro_version += 1

    def _undef(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        toks = [t for t in _lex(f.clean, rest, eol) if t.kind != WS]
        if not toks or toks[0].kind != ID:
            self.diags.error("macro name missing after #undef", dspan)
            return
        if self.macros.pop(toks[0].text, None) is not None:
            self.macro_version += 1

    def _error(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        message = " ".join(f.clean[rest:eol].split())
        self.diags.error(f"#error {message}".rstrip(), dspan)

    def _warning(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        message = " ".join(f.clean[rest:eol].split())
        self.diags.warning(f"#warning {message}".rstrip(), dspan)

    def _pragma(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        toks = [t for t in _lex(f.clean, rest, eol) if t.kind != WS]
        if not toks:
            self.diags.note("empty #pragma ignored", dspan)
            return
        name = toks[0].text
        if name == "once":
            self.once.add(f.key)
        elif name == "pack_matrix":
            words = [t.text for t in toks[1:]]
            if len(words) != 3 or words[0] != "(" or words[2] != ")" or words[1] not in (
                    "row_major", "column_major"):
                self.diags.error("malformed '#pragma pack_matrix': expected "
                                 "(row_major) or (column_major)", self._span_of(f, toks[0]))
                return
            line = f"#pragma pack_matrix({words[1]})"
            self._expanded(line, f.span(ls, eol - ls))
        else:
            self.diags.note(f"#pragma {name} ignored", self._span_of(f, toks[0]))

    def _line_directive(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        self._line(f, rest, eol, dspan)

    def _line(self, f: _File, start: int, eol: int, dspan: Span) -> None:
        toks = [t for t in _lex(f.clean, start, eol) if t.kind != WS]
        if not toks or toks[0].kind != NUM or not toks[0].text.isdigit():
            self.diags.error("#line directive requires a positive integer argument", dspan)
            return
        number = int(toks[0].text)
        if not 1 <= number <= 2147483647:
            self.diags.error("#line number out of range", self._span_of(f, toks[0]))
            return
        path = f.vfile.path
        if len(toks) > 1:
            if toks[1].kind != STR or not toks[1].text.startswith('"'):
                self.diags.error("invalid filename for #line directive", self._span_of(f, toks[1]))
                return
            path = toks[1].text[1:-1]
        # The line after this directive gets `number`.
        next_line = f.source.location(f.to_src(eol))[0] + 1
        f.vfile = _PresumedFile(f.source, path, number - next_line)
        self._last = None

    # --- #include --------------------------------------------------------------------------

    def _include(self, f: _File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        text = f.clean
        body = text[rest:eol].strip()
        at = rest + (len(text[rest:eol]) - len(text[rest:eol].lstrip()))
        name, nspan = None, dspan
        if body[:1] in ('"', "<"):
            close = body.find('"' if body[0] == '"' else ">", 1)
            if close > 0:
                name = body[1:close]
                nspan = f.span(at, close + 1)
        else:
            toks = [t for t in self._expand(f, _lex(text, rest, eol), None, 0) if t.kind != WS]
            joined = "".join(t.text for t in toks)
            if (len(joined) >= 2 and joined[0] + joined[-1] in ('""', "<>")):
                name = joined[1:-1]
        if not name:
            self.diags.error('expected "FILENAME" or <FILENAME>', dspan)
            return
        if len(self.stack) >= MAX_INCLUDE_DEPTH:
            raise self.diags.fatal(f"#include nested more than {MAX_INCLUDE_DEPTH} deep", nspan)
        found = self._resolve(f, name, nspan)
        if found is None:
            return
        display, real = found
        if real in self.once:
            return
        child = self.cache.get(real)
        if child is not None:
            guard = child.guard()
            if guard is not None and guard in self.macros:
                return  # the whole file is inside `#ifndef guard`: it would give nothing
        if any(s.key == real for s in self.stack):
            names = [s.source.path for s in self.stack]
            first = [s.key for s in self.stack].index(real)
            cycle = " -> ".join(names[first:] + [display])
            raise self.diags.fatal(f"include cycle: {cycle}", nspan)
        if child is None:
            child = self._read(display, real, nspan)
            if child is None:
                return
            self.cache[real] = child
            self.includes.append(display)
        child.vfile = child.source
        self._run(child)
        self._last = None

    def _allowed(self, real: str, folder: str) -> bool:
        if self.allow_any:
            return True
        for root in [os.path.realpath(folder)] + self.roots:
            if real == root or real.startswith(root.rstrip(os.sep) + os.sep):
                return True
        return False

    def _resolve(self, f: _File, name: str, nspan: Span) -> tuple[str, str] | None:
        """(display path, real path) of an #include; the file's folder first, then -I."""
        shown_dir = os.path.dirname(f.source.path)
        candidates = [(f.folder, shown_dir)] + [
            (os.path.join(self.cwd, d), d) for d in self.include_dirs]
        refused = False
        for folder, shown in candidates:
            real = os.path.realpath(os.path.join(folder, name))
            if not self._allowed(real, f.folder):
                refused = True  # checked before looking at the file at all
                continue
            if os.path.isfile(real):
                return os.path.normpath(os.path.join(shown, name)), real
        if refused:
            self.diags.error(
                f"#include '{name}' refused: it is outside the including file's folder, the -I "
                "folders and the working directory (use --allow-any-include to permit it)",
                nspan)
        else:
            self.diags.error(f"cannot find include file '{name}'", nspan)
        return None

    def _read(self, display: str, real: str, nspan: Span) -> _File | None:
        from hlslc.compiler import decode_source

        try:
            with open(real, "rb") as fh:
                data = fh.read(MAX_INCLUDE_BYTES + 1)
        except OSError as exc:
            self.diags.error(f"cannot read include file '{display}': {exc.strerror or exc}",
                             nspan)
            return None
        if len(data) > MAX_INCLUDE_BYTES:
            self.diags.error(f"include file '{display}' is larger than "
                             f"{MAX_INCLUDE_BYTES // (1024 * 1024)} MB", nspan)
            return None
        scratch = Diagnostics()
        try:
            source = decode_source(display, data, scratch)
        except CompileError:
            d = scratch.items[-1]
            where = f" (line {d.span.line}, column {d.span.col})" if d.span else ""
            self.diags.error(f"cannot include '{display}': {d.message}{where}", nspan)
            return None
        return _File(source, real, os.path.dirname(real), self.diags)


_HANDLERS = {
    "define": _Preprocessor._define,
    "undef": _Preprocessor._undef,
    "include": _Preprocessor._include,
    "error": _Preprocessor._error,
    "warning": _Preprocessor._warning,
    "pragma": _Preprocessor._pragma,
    "line": _Preprocessor._line_directive,
}


# --- #if expressions ---------------------------------------------------------------------------

_BINARY = {"||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7, "<=": 7,
           ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10}
_INT_LITERAL = re.compile(r"(0[xX][0-9a-fA-F]+|0[bB][01]+|0[0-7]*|[1-9][0-9]*)([uUlL]*)")
_M64 = (1 << 64) - 1


def _wrap(v: int, unsigned: bool) -> int:
    v &= _M64
    if not unsigned and v >= 1 << 63:
        v -= 1 << 64
    return v


class _Eval:
    """C integer arithmetic on 64-bit values, `live` false in a branch && / || / ?: skips
    (where division by zero is no error, as in C)."""

    def __init__(self, toks: list[_Tok]) -> None:
        self.toks = toks
        self.i = 0
        self.depth = 0

    def run(self) -> int:
        value, _ = self.cond(True)
        if self.i < len(self.toks):
            t = self.toks[self.i]
            raise _ExprError(f"unexpected '{t.text}' in preprocessor expression", t)
        return value

    def peek(self) -> _Tok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def expect(self, text: str) -> None:
        t = self.peek()
        if t is None or t.text != text:
            raise _ExprError(f"expected '{text}' in preprocessor expression",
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
    def arith(op: str, lhs, rhs, live: bool, tok: _Tok) -> tuple[int, bool]:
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
                    raise _ExprError("division by zero in preprocessor expression", tok)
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
            raise _ExprError("expected a value in preprocessor expression",
                             self.toks[-1] if self.toks else None)
        self.i += 1
        if t.kind == PUNCT and t.text in ("+", "-", "~", "!", "("):
            self.depth += 1
            if self.depth > MAX_EXPR_NESTING:
                raise _ExprError(f"preprocessor expression nested more than "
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
        raise _ExprError(f"invalid token '{t.text}' in preprocessor expression", t)

    @staticmethod
    def number(t: _Tok) -> tuple[int, bool]:
        m = _INT_LITERAL.fullmatch(t.text)
        if m is None or len(m.group(2)) > 3:
            raise _ExprError(f"invalid integer constant '{t.text}' in preprocessor expression",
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
            raise _ExprError(f"integer constant '{t.text}' is too large", t)
        unsigned = "u" in m.group(2).lower() or value >= 1 << 63
        return value, unsigned
