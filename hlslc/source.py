"""Source files and spans.

Every diagnostic and every IR node points back at the *original* HLSL text: the file the user
wrote (or an included one), a 1-based line and column, and, when the text came out of a macro,
the span of the macro invocation it was expanded from.  The preprocessor produces an
`OriginMap` from offsets in its output to such spans; the parser asks that map for the span of
every node, so nothing after the preprocessor ever sees preprocessed coordinates.

`read_source`/`decode_source` are the one way bytes become a `SourceFile` (the main file and
every #include): UTF-8 with an optional BOM, newlines normalized to '\n'; NUL bytes or
undecodable input are a fatal diagnostic at the offending line and column.  This module imports
no other stage (the diagnostics sink is passed in), so every stage may import it.
"""

from __future__ import annotations

import re
from bisect import bisect_right

from hlslc.record import Record, field

TYPE_CHECKING = False  # (not typing's: importing typing costs milliseconds)
if TYPE_CHECKING:
    from hlslc.diagnostics import Diagnostics

_NEWLINE = re.compile("\n")


class SourceFile(Record, eq=False, frozen=False):
    """One file as read from disk (or given as a string); `path` is what diagnostics print."""

    path: str
    text: str
    _line_starts: list[int] = field(default_factory=list, repr=False)

    def line_starts(self) -> list[int]:
        if not self._line_starts:
            self._line_starts = [0] + [m.end() for m in _NEWLINE.finditer(self.text)]
        return self._line_starts

    def line_text(self, line: int) -> str:
        """The text of 1-based `line` without its newline ('' past the end)."""
        starts = self.line_starts()
        if line < 1 or line > len(starts):
            return ""
        start = starts[line - 1]
        end = self.text.find("\n", start)
        return self.text[start:] if end < 0 else self.text[start:end]

    def location(self, offset: int) -> tuple[int, int]:
        """1-based (line, column) of a character offset."""
        starts = self.line_starts()
        i = bisect_right(starts, offset) - 1
        return i + 1, offset - starts[i] + 1


class Span(Record):
    """A range in an original source file: start line/column (1-based) and a length in columns.

    `expanded_from` is the span of the macro invocation whose expansion produced this text.
    """

    file: SourceFile
    line: int
    col: int
    length: int = 1
    expanded_from: Span | None = None

    @staticmethod
    def at_offset(file: SourceFile, offset: int, length: int = 1) -> Span:
        line, col = file.location(offset)
        return Span(file, line, col, max(1, length))

    def __repr__(self) -> str:
        return f"{self.file.path}:{self.line}:{self.col}"


class _Segment(Record):
    out_start: int  # first offset in the preprocessed text
    file: SourceFile
    src_start: int  # offset in `file` of the first character, or -1 for macro text
    span: Span | None  # for macro text: the invocation span every offset maps to


class OriginMap:
    """Maps offsets in preprocessed text back to spans in the original files.

    The preprocessor appends segments in output order: a run of characters copied verbatim from
    a file (each offset maps to its own column) or a run produced by a macro expansion (every
    offset maps to the invocation, since the replacement text has no place of its own).
    """

    def __init__(self) -> None:
        self._starts: list[int] = []
        self._segments: list[_Segment] = []

    def add_copied(self, out_start: int, file: SourceFile, src_start: int) -> None:
        self._add(_Segment(out_start, file, src_start, None))

    def add_expanded(self, out_start: int, span: Span) -> None:
        self._add(_Segment(out_start, span.file, -1, span))

    def _add(self, seg: _Segment) -> None:
        if self._starts and self._starts[-1] == seg.out_start:
            self._starts.pop()
            self._segments.pop()
        self._starts.append(seg.out_start)
        self._segments.append(seg)

    def span(self, out_offset: int, length: int = 1) -> Span:
        # The parser asks this once per AST node: Span.at_offset is inlined for plain files.
        if not self._segments:
            raise LookupError("empty origin map")
        i = bisect_right(self._starts, out_offset) - 1
        seg = self._segments[i if i > 0 else 0]
        if seg.span is not None:
            return seg.span
        file = seg.file
        offset = seg.src_start + (out_offset - seg.out_start)
        if type(file) is not SourceFile:  # a subclass may place offsets its own way (#line)
            return Span.at_offset(file, offset, length)
        starts = file._line_starts or file.line_starts()
        line = bisect_right(starts, offset) - 1
        return Span(file, line + 1, offset - starts[line] + 1, length if length > 1 else 1)


def read_source(path: str, diags: Diagnostics) -> SourceFile:
    """Read a file as UTF-8 (BOM allowed; other bytes as Windows-1252, with a warning);
    binary input is an error."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as exc:
        raise diags.fatal(f"cannot open '{path}': {exc.strerror or exc}", None) from None
    return decode_source(path, data, diags)


def decode_source(path: str, data: bytes, diags: Diagnostics) -> SourceFile:
    """`data` as the text of `path`: UTF-8 (BOM allowed); a NUL byte is fatal, at its place.

    Bytes that are not UTF-8 are read as Windows-1252 (whose printable range contains
    Latin-1's; the five bytes it leaves undefined map as Latin-1 does) with a warning at the
    first one: old D3D samples carry such bytes in their comments.  Outside comments and
    strings a non-ASCII character is then the lexer's error, at its place."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    if b"\x00" in data:
        line = data[: data.index(b"\x00")].count(b"\n") + 1
        raise diags.fatal("file looks binary (contains a NUL byte)",
                          Span(SourceFile(path, ""), line, 1))
    bad = None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        bad = exc.start
        text = "".join(chr(b) if b in _CP1252_UNDEFINED else bytes((b,)).decode("cp1252")
                       for b in data) if _has_undefined(data) else data.decode("cp1252")
    source = SourceFile(path, text.replace("\r\n", "\n").replace("\r", "\n"))
    if bad is not None:
        line = data[:bad].count(b"\n") + 1
        col = len(data[data.rfind(b"\n", 0, bad) + 1:bad].decode("cp1252", "replace")) + 1
        diags.warning(f"file is not valid UTF-8 (byte 0x{data[bad]:02x}); read as "
                      "Windows-1252 (Latin-1)", Span(source, line, col))
    return source


_CP1252_UNDEFINED = frozenset((0x81, 0x8D, 0x8F, 0x90, 0x9D))


def _has_undefined(data: bytes) -> bool:
    return any(b in data for b in (b"\x81", b"\x8d", b"\x8f", b"\x90", b"\x9d"))
