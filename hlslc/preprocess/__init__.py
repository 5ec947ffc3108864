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

The package, bottom up: `lex` (pp-tokens, comment and splice removal, files and `#line`),
`macros` (#define and expansion), `conditions` (#if and its evaluator), `includes` (#include
and the allowed folders); this module is the driver that walks a file's lines, dispatches
directives to those three mixins and writes the output with its origin map.
"""

from __future__ import annotations

import bisect
import os
import re

from hlslc.diagnostics import Diagnostics
from hlslc.preprocess.conditions import MAX_EXPR_NESTING, Cond, Conditionals
from hlslc.preprocess.includes import MAX_INCLUDE_BYTES, MAX_INCLUDE_DEPTH, Includes
from hlslc.preprocess.lex import (
    DIRECTIVE_AT,
    IDENT,
    NUM,
    STR,
    WS,
    File,
    PresumedFile,
    Tok,
    could_paste,
    pp_tokens,
    span_of,
)
from hlslc.preprocess.macros import (
    DYNAMIC_MACROS,
    MAX_EXPANDED_CHARS,
    MAX_EXPANDED_TOKENS,
    MAX_MACRO_NESTING,
    Macro,
    MacroExpansion,
)
from hlslc.record import Record
from hlslc.source import OriginMap, SourceFile, Span

# Far above what a real shader needs, and low enough that hitting it takes a fraction of a
# second (the other limits live with what they limit).
MAX_OUTPUT_CHARS = 16 * 1024 * 1024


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


_DIRECTIVE_LINE = re.compile(r"^[ \t\f\v]*#", re.M)
_DIRECTIVE_HEAD = re.compile(r"[ \t\f\v]*#[ \t\f\v]*([A-Za-z_]\w*|\d+)?", re.A)


class _Preprocessor(MacroExpansion, Conditionals, Includes):
    """One run: the state every half shares, the line walk, text expansion and the output."""

    def __init__(self, diags: Diagnostics, include_dirs: list[str], allow_any: bool,
                 cwd: str) -> None:
        self.diags = diags
        self.cwd = os.path.abspath(cwd)
        self.include_dirs = list(include_dirs)
        self.allow_any = allow_any
        self.roots = [os.path.realpath(self.cwd)]
        for d in include_dirs:
            self.roots.append(os.path.realpath(os.path.join(self.cwd, d)))
        self.macros: dict[str, Macro] = {}
        self.out: list[str] = []
        self.length = 0
        self.origin = OriginMap()
        self.includes: list[str] = []
        self.stack: list[File] = []
        self.once: set[str] = set()
        self.cache: dict[str, File] = {}
        self.expanded_tokens = 0
        self.macro_version = 0  # bumped by every change to `macros`
        self._finder_version = -1
        self._finder: re.Pattern[str] | None = None
        self.hide_sets: dict[tuple[frozenset[str], str], frozenset[str]] = {}
        self.expanded_chars = 0
        self.outer: tuple[str, Span] | None = None  # the macro the user wrote, for limits
        self._where: tuple[File, int] | None = None
        self.dynamic: dict[str, Macro] = {}  # __LINE__/__FILE__ while not redefined
        self.in_condition = False  # expanding an #if expression: `defined X` keeps its X
        # The last segment added to `origin`: (file, out_end, src_end) of a copy, or a Span.
        self._last: tuple[SourceFile, int, int] | Span | None = None

    # --- driving ---------------------------------------------------------------------------

    def command_line(self, defines: dict[str, str | None], undefines: list[str]) -> None:
        """-D and -U act as #define / #undef lines of a file named '<command line>', after the
        predefined `__LINE__` and `__FILE__` (whose expansion `_expand` makes at each use)."""
        lines = [f"#define {name}\n" for name in DYNAMIC_MACROS]
        for name, value in defines.items():
            value = "1" if value is None else value.replace("\n", " ")
            lines.append(f"#define {name} {value}\n")
        lines.extend(f"#undef {name}\n" for name in undefines)
        self._run(File(SourceFile("<command line>", "".join(lines)), "<command line>",
                        self.cwd, self.diags))
        self.dynamic = {name: self.macros[name] for name in DYNAMIC_MACROS
                        if name in self.macros}
        self.out, self.length, self.origin, self._last = [], 0, OriginMap(), None

    def run_main(self, source: SourceFile) -> None:
        path = os.path.join(self.cwd, source.path)
        if os.path.isfile(path):
            key, folder = os.path.realpath(path), os.path.dirname(os.path.abspath(path))
        else:
            key, folder = f"<{source.path}>", self.cwd
        self.roots.append(os.path.realpath(folder))
        main = File(source, key, folder, self.diags)
        self._run(main)
        if not self.out or not self.out[-1].endswith("\n"):
            self._copy_text(main, len(main.clean), "\n")

    def where(self) -> Span | None:
        if self._where is None:
            return None
        f, off = self._where
        return f.span(min(off, len(f.clean)))

    def _run(self, f: File) -> None:
        """Preprocess one whole file into the output."""
        self.stack.append(f)
        text = f.clean
        conds: list[Cond] = []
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

    def _copy(self, f: File, a: int, b: int) -> None:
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

    def _copy_text(self, f: File, a: int, text: str) -> None:
        """Emit `text` (whitespace) mapped from cleaned offset `a` on."""
        self._segment(f, f.to_src(a))
        self._append(text)
        self._last = None

    def _segment(self, f: File, src: int) -> None:
        if self._last != (f.vfile, self.length, src):
            self.origin.add_copied(self.length, f.vfile, src)

    def _expanded(self, text: str, span: Span) -> None:
        if self._last is not span:
            self.origin.add_expanded(self.length, span)
        self._append(text)
        self._last = span

    def _blank(self, f: File, a: int, b: int) -> None:
        """A skipped block: only its newlines come out."""
        n = f.clean.count("\n", a, b)
        if n:
            self._copy_text(f, a, "\n" * n)

    # --- text lines ------------------------------------------------------------------------

    def _text(self, f: File, a: int, b: int) -> int:
        """Copy or expand the non-directive lines [a, b); returns where it stopped (past b when
        a macro call's arguments ran over the following lines)."""
        if a >= b:
            return a
        text = f.clean
        names = self.macros.keys()
        if not names or names.isdisjoint(IDENT.findall(text, a, b)):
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
            if names.isdisjoint(IDENT.findall(text, i, e)):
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

    def _expand_line(self, f: File, a: int, e: int) -> int:
        text = f.clean
        self._where = (f, a)
        end = e

        def feed() -> list[Tok]:
            # A call's arguments (or its '(') may be on the next lines, up to a directive.
            nonlocal end
            if end >= len(text) or re.compile(DIRECTIVE_AT).match(text, end):
                return []
            nl = text.find("\n", end)
            nxt = len(text) if nl < 0 else nl + 1
            toks = pp_tokens(text, end, nxt)
            end = nxt
            return toks

        toks = self._expand(f, pp_tokens(text, a, e), feed, 0)
        self._emit(f, toks)
        # Newlines inside a call's arguments are gone; put them back to keep lines aligned.
        extra = text.count("\n", a, end) - sum(t.text.count("\n") for t in toks
                                                if t.kind == WS and type(t.origin) is int)
        if extra > 0:
            self._copy_text(f, end, "\n" * extra)
        return end

    def _emit(self, f: File, toks: list[Tok]) -> None:
        run_a = run_b = -1
        prev: Tok | None = None
        for t in toks:
            o = t.origin
            contiguous = type(o) is int and o == run_b
            if (not contiguous and prev is not None and prev.kind != WS and t.kind != WS
                    and t.text and could_paste(prev.text, t.text)):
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

    # --- directives ------------------------------------------------------------------------

    def _directive(self, f: File, ls: int, eol: int, conds: list[Cond], active: bool) -> None:
        text = f.clean
        head = _DIRECTIVE_HEAD.match(text, ls, eol)
        assert head is not None
        name = head.group(1)
        name_at = head.start(1) if name else head.end()
        rest = head.end()
        dspan = f.span(name_at, len(name) if name else 1)
        if name in ("if", "ifdef", "ifndef"):
            if not active:
                conds.append(Cond(name, dspan, False, False, True))
                return
            value = self._condition(f, name, rest, eol, dspan)
            conds.append(Cond(name, dspan, True, value, value))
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

    def _error(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        message = " ".join(f.clean[rest:eol].split())
        self.diags.error(f"#error {message}".rstrip(), dspan)

    def _warning(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        message = " ".join(f.clean[rest:eol].split())
        self.diags.warning(f"#warning {message}".rstrip(), dspan)

    def _pragma(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        toks = [t for t in pp_tokens(f.clean, rest, eol) if t.kind != WS]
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
                                 "(row_major) or (column_major)", span_of(f, toks[0]))
                return
            line = f"#pragma pack_matrix({words[1]})"
            self._expanded(line, f.span(ls, eol - ls))
        else:
            self.diags.note(f"#pragma {name} ignored", span_of(f, toks[0]))

    def _line_directive(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
        self._line(f, rest, eol, dspan)

    def _line(self, f: File, start: int, eol: int, dspan: Span) -> None:
        toks = [t for t in pp_tokens(f.clean, start, eol) if t.kind != WS]
        if not toks or toks[0].kind != NUM or not toks[0].text.isdigit():
            self.diags.error("#line directive requires a positive integer argument", dspan)
            return
        number = int(toks[0].text)
        if not 1 <= number <= 2147483647:
            self.diags.error("#line number out of range", span_of(f, toks[0]))
            return
        path = f.vfile.path
        if len(toks) > 1:
            if toks[1].kind != STR or not toks[1].text.startswith('"'):
                self.diags.error("invalid filename for #line directive", span_of(f, toks[1]))
                return
            path = toks[1].text[1:-1]
        # The line after this directive gets `number`.
        next_line = f.source.location(f.to_src(eol))[0] + 1
        f.vfile = PresumedFile(f.source, path, number - next_line)
        self._last = None


_HANDLERS = {
    "define": _Preprocessor._define,
    "undef": _Preprocessor._undef,
    "include": _Preprocessor._include,
    "error": _Preprocessor._error,
    "warning": _Preprocessor._warning,
    "pragma": _Preprocessor._pragma,
    "line": _Preprocessor._line_directive,
}


__all__ = [
    "MAX_EXPANDED_CHARS", "MAX_EXPANDED_TOKENS", "MAX_EXPR_NESTING", "MAX_INCLUDE_BYTES",
    "MAX_INCLUDE_DEPTH", "MAX_MACRO_NESTING", "MAX_OUTPUT_CHARS", "Preprocessed", "preprocess",
]
