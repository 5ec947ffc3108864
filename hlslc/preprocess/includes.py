"""#include: name resolution, the allowed-folder rule, include guards and #pragma once.

Stage: part of `hlslc.preprocess`; `Includes` is a mixin of the driver
(`hlslc.preprocess._Preprocessor`).  Invariants:

* A quoted or bracketed name is looked up in the including file's folder, then in each -I
  folder, in order; a name written as macros is expanded first.
* Unless --allow-any-include, a candidate path (after resolving links) outside the including
  file's folder, the main file's folder, the -I folders and the working directory is refused
  before the file is tested or opened (only its path is resolved).
* Each file is read and cleaned once per run (`cache`); `includes` lists the display paths
  read, in order, once each.  A file under `#pragma once`, or one that is wholly
  `#ifndef G ... #endif` with G defined, is skipped without being rescanned.
* Depth is capped by MAX_INCLUDE_DEPTH and file size by MAX_INCLUDE_BYTES; a cycle is a fatal
  error naming the chain; undecodable bytes are an error at the #include.
"""

from __future__ import annotations

import os

from hlslc.diagnostics import CompileError, Diagnostics
from hlslc.preprocess.lex import WS, File, pp_tokens
from hlslc.source import Span, decode_source

MAX_INCLUDE_DEPTH = 64  # far above a real shader's, and cheap to reach
MAX_INCLUDE_BYTES = 16 * 1024 * 1024


class Includes:
    """The driver's #include half.

    Reads the driver's `cwd`, `include_dirs`, `allow_any`, `roots`, `macros` and `stack`;
    updates `once` (read by #pragma once), `cache` and `includes`; expands a macro-written name
    through `MacroExpansion` and runs the included file through the driver's `_run`.
    """

    def _include(self, f: File, ls: int, rest: int, eol: int, dspan: Span) -> None:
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
            toks = [t for t in self._expand(f, pp_tokens(text, rest, eol), None, 0) if t.kind != WS]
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

    def _resolve(self, f: File, name: str, nspan: Span) -> tuple[str, str] | None:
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

    def _read(self, display: str, real: str, nspan: Span) -> File | None:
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
        for d in scratch.items:  # a warning (bytes read as Windows-1252), at its own place
            self.diags.warning(d.message, d.span)
        return File(source, real, os.path.dirname(real), self.diags)
