"""Parse: preprocessed HLSL text -> `ast.TranslationUnit`.

Stage contract (see hlslc/compiler.py): `parse(text, origin, diags)` returns the AST of the
whole text or raises `CompileError` after reporting exactly one error (an LALR parser cannot
recover well, so the first syntax error ends the parse).  Nothing else escapes: lexer and
parser failures, nesting limits and bad literals all become diagnostics with a span.

How it works (the modules, in order):
- grammar.lark is the one definition of the syntax.  `python -m hlslc.front.gen_tables` runs
  Lark's analysis of it at development time and writes _tables.py (plain literals: the
  terminals, the LALR table, how each rule's children reach the builder); lexer.py and
  lalr.py run those tables the way Lark's contextual lexer and LALR parser would.  A process
  pays about 3 ms to set that up and never imports Lark.  When grammar.lark no longer matches
  the tables' hash (edited, not regenerated), parsing in a source checkout fails with
  `StaleTables` (an internal error naming the fix), never silently switching paths (an
  installed copy trusts the tables its build generated and tested).  With HLSLC_PARSER=lark,
  Lark itself runs the grammar instead (its analysis cached on disk in the user cache dir);
  both paths give the same trees and the same diagnostics (tests/test_parser_tables.py).
- build.py holds what runs during a parse: the postlexer (`TypeNames`, which tells type
  names from other identifiers so the LALR(1) grammar needs no backtracking) and the
  builder, which makes each AST node at its reduction (lalr.Parser, or Lark with the
  builder as `transformer=`).
- syntax_errors.py words the one error a failed parse reports.
- This module chooses the path, shares one postlexer and builder between parses (under a
  lock), and turns every failure into a diagnostic.

Invariants of the result:
- Every node has `span` = origin.span(start, length) of the text it covers.
- No node is nested deeper than NESTING_LIMIT (AST depth), and no bracket nests deeper than
  NESTING_LIMIT, so later stages may recurse over the AST without hitting Python's recursion
  limit (a few frames per level stay well under the default 1000).
"""

from __future__ import annotations

import _thread  # not `threading`: its import costs a millisecond of every process
import os
import sys

from hlslc.diagnostics import Diagnostics
from hlslc.front import ast
from hlslc.front.build import (
    BUILTIN_TYPES,
    NESTING_LIMIT,
    RESOURCE_TYPES,
    Builder,
    State,
    TooDeep,
    TypeNames,
    span_at,
)
from hlslc.front.lexer import Token, UnexpectedCharacters, UnexpectedInput, UnexpectedToken
from hlslc.source import OriginMap

GRAMMAR_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "grammar.lark")

# --- the two ways to run the grammar ------------------------------------------------------------
#
# The table path (the default): _tables.py, generated from grammar.lark by gen_tables, is run
# by lexer.Lexer and lalr.Parser; a process pays ~3 ms to set it up and never imports Lark.
# The Lark path: Lark compiles grammar.lark itself (tens of ms even with its disk cache).  It
# runs only when HLSLC_PARSER=lark (grammar work; tests run both paths and compare).  Tables
# older than grammar.lark (its hash differs) are an error, not a reason to switch paths: a
# silent switch would hide a stale build and cost every process ~90 ms.

_POSTLEX = TypeNames()
_BUILDER = Builder()
_LOCK = _thread.allocate_lock()  # the postlexer and builder keep per-parse state
_LARK = None  # the process's Lark object (Lark path), built on first use


class _Tables:
    """The table path's lexer and parser (built once per process)."""

    def __init__(self, tables) -> None:
        from hlslc.front.lalr import Parser
        from hlslc.front.lexer import Lexer

        self.parser = Parser(tables, _BUILDER)
        self.lexer = Lexer(tables, self.parser.rows)
        self.literals = tables.LITERALS


_TABLES: _Tables | None = None  # built on first use
_TABLES_FRESH: bool | None = None  # whether _tables.py matches grammar.lark (None: unchecked)


def _sha256_hex(data: bytes) -> str:
    # CPython's own SHA-256 module: hashlib would load OpenSSL (~4 ms of start-up).
    try:
        if sys.version_info >= (3, 12):
            from _sha2 import sha256
        else:
            from _sha256 import sha256
    except ImportError:
        from hashlib import sha256
    return sha256(data).hexdigest()


def _table_path() -> _Tables:
    global _TABLES
    if _TABLES is None:
        from hlslc.front import _tables

        with _LOCK:
            if _TABLES is None:
                _TABLES = _Tables(_tables)
    return _TABLES


def _in_checkout() -> bool:
    """Whether hlslc runs from a source checkout (setup.py beside the package), the one place
    grammar.lark gets edited: only there is it hashed against the tables (~0.4 ms of every
    process).  An installed copy holds the tables its build generated and tested."""
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.isfile(os.path.join(os.path.dirname(os.path.dirname(here)), "setup.py"))


class StaleTables(RuntimeError):
    """_tables.py does not match grammar.lark: a build error, not the user's (exit 3)."""


def _fresh_tables() -> _Tables:
    """The table path; `StaleTables` when _tables.py does not match grammar.lark."""
    global _TABLES_FRESH
    if _TABLES_FRESH is None:
        try:
            from hlslc.front import _tables
        except ImportError:
            _TABLES_FRESH = False
        else:
            try:
                digest = None  # no grammar to compare with: trust the tables
                if _in_checkout():
                    with open(GRAMMAR_PATH, "rb") as f:
                        digest = _sha256_hex(f.read())
            except OSError:
                pass
            _TABLES_FRESH = digest in (None, _tables.GRAMMAR_SHA256)
    if not _TABLES_FRESH:
        raise StaleTables(f"{os.path.dirname(GRAMMAR_PATH)}/_tables.py does not match "
                          "grammar.lark: run python -m hlslc.front.gen_tables")
    return _table_path()


class _LarkPostLex:
    """The postlexer as Lark sees it: Lark's tokens become ours, then `TypeNames` runs, so
    the builder and the error wording see the same tokens on both paths."""

    always_accept = TypeNames.always_accept

    def process(self, stream):
        return _POSTLEX.process(
            Token(t.type, t.value, t.start_pos, t.end_pos) for t in stream)


_LARK_OPTIONS = dict(parser="lalr", lexer="contextual", maybe_placeholders=True,
                     propagate_positions=False)


def _cache_dir() -> str:
    env = os.environ.get("HLSLC_CACHE_DIR")
    if env:
        return env
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "hlslc")


def _cache_path(grammar: str) -> str:
    import lark

    key = "\0".join((grammar, lark.__version__, sys.version.split()[0], repr(_LARK_OPTIONS)))
    digest = _sha256_hex(key.encode("utf-8"))[:20]
    return os.path.join(_cache_dir(), f"grammar-{digest}.lark")


def build_lark(use_cache: bool = True, **extra):
    """Compile grammar.lark with Lark, our postlexer and builder attached (the Lark path;
    gen_tables and the tests use it too).  With `use_cache`, Lark keeps the analysed tables
    in the user cache dir (keyed by a hash of the grammar, the options and the Lark version;
    a stale or torn file is rebuilt).  `extra` options (tests pass debug=True) turn the cache
    off."""
    from lark import Lark

    with open(GRAMMAR_PATH, encoding="utf-8") as f:
        grammar = f.read()
    cache: str | bool = False
    if use_cache and not extra:
        path = _cache_path(grammar)
        try:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            cache = path
        except OSError:
            pass  # no writable cache dir: every process analyses the grammar (slower start)
    return Lark(grammar, transformer=_BUILDER, postlex=_LarkPostLex(), cache=cache,
                **_LARK_OPTIONS, **extra)


def _get_lark():
    global _LARK
    if _LARK is None:
        _LARK = build_lark()
    return _LARK


# --- the stage entry point ---------------------------------------------------------------------


def parse(text: str, origin: OriginMap, diags: Diagnostics) -> ast.TranslationUnit:
    """Parse preprocessed `text`; spans come from `origin`.  Raises CompileError on error."""
    if os.environ.get("HLSLC_PARSER") == "lark":
        return parse_with(_get_lark(), text, origin, diags)
    return _run(text, origin, diags, _fresh_tables(), None)


def parse_with(parser, text: str, origin: OriginMap,
               diags: Diagnostics) -> ast.TranslationUnit:
    """`parse` on the Lark path with a given Lark object from `build_lark` (tests use it on
    fresh builds)."""
    return _run(text, origin, diags, None, parser)


def parse_tables(text: str, origin: OriginMap,
                 diags: Diagnostics) -> ast.TranslationUnit:
    """`parse` on the table path, even if the tables are stale (tests compare the paths)."""
    return _run(text, origin, diags, _table_path(), None)


def _run(text: str, origin: OriginMap, diags: Diagnostics, tables: _Tables | None,
         lark_parser) -> ast.TranslationUnit:
    state = State(text, origin, diags)
    with _LOCK:  # the postlexer and builder are shared by every parse
        _POSTLEX.state = state
        _BUILDER.state = state
        try:
            if tables is not None:
                state.literals = tables.literals
                stack: list[int] = []
                tokens = _POSTLEX.process(tables.lexer.lex(text, stack))
                tree = tables.parser.parse(tokens, stack)
            else:
                state.literals = _lark_literals(lark_parser)
                tree = _lark_parse(lark_parser, text)
        except TooDeep as exc:
            raise diags.fatal(f"nesting too deep (limit {NESTING_LIMIT})",
                              span_at(state, exc.start, exc.length)) from None
        except UnexpectedInput as exc:
            # Only a failed parse pays for loading the error wording.
            from hlslc.front.syntax_errors import syntax_error

            raise syntax_error(state, exc) from None
        except RecursionError:  # defensive: nothing here should recurse, but never crash
            raise diags.fatal(f"nesting too deep (limit {NESTING_LIMIT})",
                              span_at(state, 0, 1)) from None
        finally:
            _POSTLEX.state = None
            _BUILDER.state = None
    diags.check()
    return tree


def _lark_parse(lark_parser, text: str):
    """Lark's parse, with its syntax errors turned into ours (same fields either path)."""
    from lark import exceptions

    try:
        return lark_parser.parse(text)
    except exceptions.UnexpectedCharacters as exc:
        raise UnexpectedCharacters(exc.pos_in_stream) from None
    except exceptions.UnexpectedToken as exc:
        raise UnexpectedToken(exc.token, frozenset(exc.expected or ())) from None


def _lark_literals(lark_parser) -> dict[str, str]:
    """The text of each string terminal, as this Lark object compiled them (kept on it)."""
    literals = getattr(lark_parser, "_hlslc_literals", None)
    if literals is None:
        literals = {t.name: t.pattern.value for t in lark_parser.terminals
                    if t.pattern.type == "str"}
        lark_parser._hlslc_literals = literals
    return literals


__all__ = [
    "BUILTIN_TYPES", "NESTING_LIMIT", "RESOURCE_TYPES", "build_lark", "parse", "parse_tables",
    "parse_with",
]
