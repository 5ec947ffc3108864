"""Where each key of a TOML file is written: (line, column, length) per key path.

Stage: scene files.  `tomllib` reports syntax errors with a line and column but gives no
positions for the keys of a document it accepted, and a semantic error ("roughness must be in
[0, 1]") must point at the line of its key too.  `key_positions(text)` reads the layout of the
document -- table headers, array-of-tables headers, `key = value` lines, inline tables -- and
maps every key path to where its key starts, with array-of-tables entries numbered from 0:
`[[lights]]` twice and `type = ...` under the second gives ('lights', 1, 'type').

Invariants: only used on text tomllib has already accepted, so it may assume valid TOML; it
never raises; keys it cannot place (inside multi-line strings, say) are simply absent, and the
caller falls back to the nearest enclosing path that is present.
"""

from __future__ import annotations

import re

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
