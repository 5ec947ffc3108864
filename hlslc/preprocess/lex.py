"""The preprocessor's lexical layer: pp-tokens, comments and line splices, files.

Stage: the bottom of `hlslc.preprocess` (the driver, macros, conditions and includes all
build on it; it imports none of them).  What it guarantees:

* `File.clean` is the file's text with every comment blanked and every backslash-newline
  removed; `File.to_src` maps each cleaned offset back to the source offset it came from
  (no map at all, the usual case, when cleaning moved nothing).  Comments become
  blanks of the same width with their newlines kept, so lines and columns stay aligned;
  only a multi-line comment inside a directive line and a splice join lines, and the
  swallowed newlines are put back at the end of that logical line.
* `pp_tokens` splits cleaned text into `Tok`s with the C preprocessor's token classes
  (`WS`, `ID`, `NUM`, `STR`, `PUNCT`, `OTHER`); the tokens' texts concatenate back to the
  input exactly, and each token's `origin` is its cleaned offset.
* `PresumedFile` is a file as `#line` renames and renumbers it: spans report the presumed
  name and line, while the caret still shows the physical line.
"""

from __future__ import annotations

import bisect
import re

from hlslc.diagnostics import Diagnostics
from hlslc.source import SourceFile, Span

# What the comment pass must see: splices, comments, and literals (so '//' in a string stays).
_LEX = re.compile(r"""\\\n|//(?:[^\n\\]|\\(?s:.))*|/\*|"(?:[^"\\\n]|\\(?s:.))*"?"""
                  r"""|'(?:[^'\\\n]|\\(?s:.))*'?""")
IDENT = re.compile(r"[A-Za-z_]\w*", re.A)
TOKEN = re.compile(r"""
    (?P<ws>[ \t\f\v\r\n]+)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<num>\.?\d(?:[eEpP][+-]|[\w.])*)
  | (?P<str>"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*')
  | (?P<punct>\.\.\.|<<=|>>=|\#\#|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||::|[-+*/%&|^]=
              |[-+*/%&|^~!=<>?:;,.()\[\]{}\#])
  | (?P<other>.)""", re.X | re.A | re.S)
# Rarely needed: compiled on first use (re keeps them), not by every process at import.
DIRECTIVE_AT = r"[ \t\f\v]*#"
_GUARD_OPEN = r"\s*#[ \t]*ifndef[ \t]+([A-Za-z_]\w*)[ \t]*\n"  # re.A
_COND_DIRECTIVE = r"^[ \t]*#[ \t]*(ifdef|ifndef|if|elif|else|endif)\b"  # re.M
_PASTE_CHARS = frozenset("+-*/%&|^<>=!#.:")
EMPTY: frozenset[str] = frozenset()

WS, ID, NUM, STR, PUNCT, OTHER = "ws", "id", "num", "str", "punct", "other"

class Tok:
    """One preprocessing token.  `origin` is an offset into the current file's cleaned text
    (a token the user wrote there) or a Span (a token an expansion made)."""

    __slots__ = ("text", "kind", "origin", "hide")

    def __init__(self, text: str, kind: str, origin: int | Span, hide: frozenset[str]) -> None:
        self.text = text
        self.kind = kind
        self.origin = origin
        self.hide = hide


PLACEMARKER = Tok("", OTHER, -1, EMPTY)  # an empty argument next to '##'


def pp_tokens(text: str, start: int, end: int) -> list[Tok]:
    return [Tok(m.group(), m.lastgroup, m.start(), EMPTY)  # type: ignore[arg-type]
            for m in TOKEN.finditer(text, start, end)]


class PresumedFile(SourceFile):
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


class File:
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
        elif tok == "/*" and not re.compile(DIRECTIVE_AT).match(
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


def could_paste(left: str, right: str) -> bool:
    """Would writing `left` and `right` side by side lex as something else?"""
    a, b = left[-1], right[0]
    if (a.isalnum() or a == "_") and (b.isalnum() or b in "_."):
        return True
    return a in _PASTE_CHARS and b in _PASTE_CHARS


def span_of(f: File, t: Tok) -> Span:
    """Where `t` is: its place in `f` (a token the user wrote there) or its own Span."""
    if type(t.origin) is int:
        return f.span(t.origin, len(t.text))
    return t.origin  # type: ignore[return-value]
