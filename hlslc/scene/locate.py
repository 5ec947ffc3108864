"""Where each key of a TOML file is written: (line, column, length) per key path.

Stage: scene files.  `tomllib` reports syntax errors with a line and column but gives no
positions for the keys of a document it accepted, and a semantic error ("roughness must be in
[0, 1]") must point at the line of its key too.  `key_positions(text)` reads the layout of the
document -- table headers, array-of-tables headers, `key = value` lines, inline tables -- and
maps every key path to where its key starts, with array-of-tables entries numbered from 0:
`[[lights]]` twice and `type = ...` under the second gives ('lights', 1, 'type').

The readers of such files (scene files, hlslc.scene.schema; sampler files, hlslc.texture.sampler)
share the rest of the reading here: `read_text` (the file's text, or an error naming it),
`load_toml` (tomllib's syntax errors as `FILE:LINE:COL:
error:` diagnostics), `KeyedReader` (a semantic error at the key it is about, or the nearest
enclosing key that has a position) and `kind_of` (a value's kind in messages).

Invariants: `key_positions` is only used on text tomllib has already accepted, so it may assume
valid TOML; it never raises; keys it cannot place (inside multi-line strings, say) are simply
absent, and the caller falls back to the nearest enclosing path that is present.  tomllib is
imported only when a file is read (the runtimes import the sampler module without reading one).
"""

from __future__ import annotations

import re

from hlslc.diagnostics import CompileError, Diagnostic
from hlslc.source import SourceFile, Span

Position = tuple[int, int, int]  # 1-based line, 1-based column, length in columns

_BARE = r"[A-Za-z0-9_\-]+"
_KEY = rf"(?:{_BARE}|\"[^\"]*\"|'[^']*')"
_DOTTED = rf"{_KEY}(?:\s*\.\s*{_KEY})*"
_HEADER = re.compile(rf"^(\s*)(\[\[?)\s*({_DOTTED})\s*\]\]?")
_ASSIGN = re.compile(rf"\s*({_DOTTED})\s*=")


def _split(dotted: str) -> list[str]:
    return [p.strip().strip("\"'") for p in re.findall(_KEY, dotted)]


def _depth_change(value: str) -> int:
    """Net [ and { opened by `value`, outside strings and comments."""
    depth, quote, i = 0, "", 0
    while i < len(value):
        ch = value[i]
        if quote:
            if ch == "\\" and quote == '"':
                i += 1
            elif ch == quote:
                quote = ""
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            break
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        i += 1
    return depth


def _inline_keys(path: tuple, value: str, line: int, col0: int, out: dict) -> None:
    """Keys of inline tables inside `value` (which starts at column col0 + 1)."""
    stack: list[tuple] = []
    pending = path  # the key whose value a following '{' opens
    for m in re.finditer(rf"\{{|\}}|({_KEY})\s*=", value):
        tok = m.group(0)
        if tok == "{":
            stack.append(pending)
        elif tok == "}":
            if stack:
                stack.pop()
        elif stack:
            pending = stack[-1] + (_split(m.group(1))[0],)
            out.setdefault(pending, (line, col0 + m.start(1) + 1, len(m.group(1))))


def key_positions(text: str) -> dict[tuple, Position]:
    out: dict[tuple, Position] = {}
    counters: dict[tuple, int] = {}
    table: tuple = ()
    depth = 0
    for lineno, line in enumerate(text.split("\n"), start=1):
        if depth > 0:  # inside a multi-line array or inline table
            depth += _depth_change(line)
            continue
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        m = _HEADER.match(line)
        if m:
            parts = tuple(_split(m.group(3)))
            base: tuple = ()
            # Resolve each prefix against arrays of tables already seen ([[objects]] then
            # [objects.params] names the last object).
            for p in parts[:-1]:
                base += (p,)
                if base in counters:
                    base += (counters[base],)
            full = base + (parts[-1],)
            if m.group(2) == "[[":
                counters[full] = counters.get(full, -1) + 1
                full += (counters[full],)
            table = full
            out.setdefault(table, (lineno, len(m.group(1)) + 1, len(m.group(0).strip())))
            continue
        m = _ASSIGN.match(line)
        if m:
            path = table + tuple(_split(m.group(1)))
            out.setdefault(path, (lineno, m.start(1) + 1, len(m.group(1))))
            value = line[m.end():]
            _inline_keys(path, value, lineno, m.end(), out)
            depth = _depth_change(value)
    return out


def read_text(path: str, what: str) -> str:
    """The UTF-8 text of the `what` file at `path` ('scene', 'sampler file'), line ends as
    '\\n'; a file that cannot be read or decoded is a CompileError naming it."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as exc:
        raise CompileError([Diagnostic("error", f"cannot open {what} '{path}': "
                                       f"{exc.strerror or exc}", None)]) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise CompileError([Diagnostic("error", f"{what} '{path}' is not valid UTF-8",
                                       None)]) from None
    return text.replace("\r\n", "\n")


def load_toml(text: str, file: SourceFile) -> dict:
    """The TOML document of `text`; a syntax error is a CompileError at its line and column."""
    import tomllib

    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc)
        line, col = getattr(exc, "lineno", None), getattr(exc, "colno", None)
        if line is None:  # before Python 3.14 the position is only in the message
            m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
            line, col = (int(m.group(1)), int(m.group(2))) if m else (1, 1)
            msg = msg[:m.start()].strip() if m else msg
        raise CompileError([Diagnostic("error", f"invalid TOML: {msg}",
                                       Span(file, line, col))]) from None


class KeyedReader:
    """The base of a checker of a parsed document whose errors point at their key: `positions`
    maps key paths to (line, column, length), by default `key_positions(text)`."""

    def __init__(self, text: str, path: str, positions: dict | None = None) -> None:
        self.file = SourceFile(path, text)
        self.path = path
        self.positions = key_positions(text) if positions is None else positions

    def error(self, where: tuple, message: str) -> CompileError:
        """`message` at key path `where`, or at the nearest enclosing path with a position
        (line 1, column 1 when none has one)."""
        for n in range(len(where), -1, -1):
            pos = self.positions.get(tuple(where[:n]))
            if pos is not None:
                line, col, length = pos
                return CompileError([Diagnostic("error", message,
                                                Span(self.file, line, col, length))])
        return CompileError([Diagnostic("error", message, Span(self.file, 1, 1))])


def kind_of(value) -> str:
    """What a TOML or JSON value is, for messages: 'a boolean', 'a string', 'a list'..."""
    return {bool: "a boolean", str: "a string", list: "a list", dict: "a table"}.get(
        type(value), type(value).__name__)
