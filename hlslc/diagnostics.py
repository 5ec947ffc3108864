"""One diagnostic type for every stage, and its rendering.

A diagnostic has a severity, a message, a primary span, optional secondary labels and notes.
It renders as dxc and clang do::

    shaders/Default.hlsl:12:9: error: use of undeclared identifier 'gLight'
        float3 c = gLight.Strength;
                   ^~~~~~

Stages report through a `Diagnostics` sink; a stage that found errors raises `CompileError`
at its end (or at once, when it cannot go on), carrying everything reported so far.
"""

from __future__ import annotations

import sys

from hlslc.record import Record, field
from hlslc.source import Span

ERROR = "error"
WARNING = "warning"
NOTE = "note"


class Label(Record):
    """A secondary place that explains the primary one ('previous definition is here')."""

    span: Span
    message: str


class Diagnostic(Record):
    """A message about the user's input, anchored at a span of the original source."""

    severity: str
    message: str
    span: Span | None
    labels: tuple[Label, ...] = ()
    notes: tuple[str, ...] = ()

    def render(self) -> str:
        lines = [_render_one(self.severity, self.message, self.span)]
        span = self.span
        while span is not None and span.expanded_from is not None:
            span = span.expanded_from
            lines.append(_render_one(NOTE, "expanded from here", span))
        for label in self.labels:
            lines.append(_render_one(NOTE, label.message, label.span))
        for note in self.notes:
            lines.append(f"note: {note}")
        return "\n".join(lines)


def _render_one(severity: str, message: str, span: Span | None) -> str:
    if span is None:
        return f"hlslc: {severity}: {message}"
    head = f"{span.file.path}:{span.line}:{span.col}: {severity}: {message}"
    text = span.file.line_text(span.line)
    if not text.strip():
        return head
    # Tabs are kept so the caret lines up under the same characters in a terminal.
    pad = "".join("\t" if ch == "\t" else " " for ch in text[: span.col - 1])
    width = max(1, min(span.length, len(text) - span.col + 1))
    return f"{head}\n{text}\n{pad}^{'~' * (width - 1)}"


class CompileError(Exception):
    """Raised when the input has errors; carries every diagnostic reported so far."""

    def __init__(self, diagnostics: list[Diagnostic]) -> None:
        super().__init__("\n".join(d.render() for d in diagnostics))
        self.diagnostics = diagnostics


class Diagnostics(Record, frozen=False):
    """The sink every stage reports into; `check()` raises if any error was reported."""

    items: list[Diagnostic] = field(default_factory=list)
    max_errors: int = 20

    @property
    def error_count(self) -> int:
        return sum(1 for d in self.items if d.severity == ERROR)

    def error(self, message: str, span: Span | None, *, labels=(), notes=()) -> Diagnostic:
        diag = Diagnostic(ERROR, message, span, tuple(labels), tuple(notes))
        self.items.append(diag)
        if self.error_count >= self.max_errors:
            raise CompileError(self.items)
        return diag

    def warning(self, message: str, span: Span | None, *, labels=(), notes=()) -> Diagnostic:
        diag = Diagnostic(WARNING, message, span, tuple(labels), tuple(notes))
        self.items.append(diag)
        return diag

    def note(self, message: str, span: Span | None) -> Diagnostic:
        diag = Diagnostic(NOTE, message, span)
        self.items.append(diag)
        return diag

    def fatal(self, message: str, span: Span | None, *, labels=(), notes=()) -> CompileError:
        """Report an error the stage cannot continue after; `raise diags.fatal(...)`."""
        self.items.append(Diagnostic(ERROR, message, span, tuple(labels), tuple(notes)))
        return CompileError(self.items)

    def check(self) -> None:
        if self.error_count:
            raise CompileError(self.items)

    def render(self) -> str:
        return "\n".join(d.render() for d in self.items)

    def print(self, stream=None) -> None:
        for d in self.items:
            print(d.render(), file=stream or sys.stderr)
