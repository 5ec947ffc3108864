"""Conformance case files: the TOML header in the leading comment block, loaded and checked.

Stage: conformance (input side).  A case is one file `conformance/cases/<area>/NAME.hlsl`.  Its
leading `//` comment lines, with the `//` and one following space removed, are a TOML document
(docs/conformance.md lists every key); the rest of the file is the HLSL the case runs (or
`source = "..."` names another file).  `load_case(path)` returns a `Case`; everything wrong in
a header is a `CompileError` whose diagnostics point at the header line (`FILE:LINE:COL: error:`),
never a traceback, so a case writer sees the same kind of message as a shader writer.

Invariants: a loaded `Case` is fully checked (known keys only, one expectation, rules that
parse, xfail/not_run keys that name executors), holds only plain data (it pickles for `-j`),
and its `id` -- the path below `conformance/cases` without `.hlsl` -- is stable across runs.
"""

from __future__ import annotations

import os
import re
import tomllib
from typing import Any

from hlslc.conform.compare import Rule, RuleError, parse_rule
from hlslc.conform.generators import GENERATORS
from hlslc.diagnostics import CompileError, Diagnostic
from hlslc.record import Record, field
from hlslc.source import SourceFile, Span

KINDS = ("function", "cbuffer", "image")
EXECUTORS = ("numpy", "gl", "glslang")
DTYPES = ("float16", "float32", "float64")
DEFAULT_LANES = 256

# Every key a header may use, per table; anything else is a typo and an error.
_TOP = {"kind", "description", "function", "source", "profile", "defines", "tags", "lanes",
        "seed", "dtypes", "executors", "fp", "cross", "inputs", "uniforms", "expect",
        "compare", "xfail", "not_run", "denormals", "cbuffer", "poison", "vs", "ps", "size",
        "scene", "stable", "fast", "textures", "samplers"}
_EXPECT = {"oracle", "args", "kwargs", "values", "agree", "reference"}
_COMPARE = {"output", "executor", "rule", "source"}
_INPUT = {"values", "gen", "cycle"}


class CompareEntry(Record):
    """One `[[compare]]` entry: which outputs and executors it covers, its rule and source."""

    output: str  # an output leaf ('return', 'o.x') or '*'
    executor: str  # an executor id ('gl', 'numpy', 'numpy-float16') or '*'
    rule: Rule
    source: str  # where the tolerance comes from (a spec bound or a measurement)


class Case(Record):
    """A loaded, checked case file (plain data only)."""

    id: str  # 'intrinsics/pow': the path below conformance/cases, no suffix
    path: str
    kind: str
    description: str
    source_path: str  # the HLSL file compiled (this file unless `source` names another)
    function: str | None
    profile: str | None
    defines: dict[str, str] = field(default_factory=dict)
    tags: tuple[str, ...] = ()
    lanes: int = DEFAULT_LANES
    seed: int = 0
    dtypes: tuple[str, ...] = ("float32",)
    executors: tuple[str, ...] = EXECUTORS
    fp: str = "d3d"
    stable: bool = False  # run with the --stable rewrites (hlslc.passes.stable)
    fast: tuple[str, ...] = ()  # run with these --fast rewrites (hlslc.passes.fast)
    denormals: str = "either"  # 'either': a flushed result passes too; 'exact': it does not
    cross: tuple[str, ...] = ()
    inputs: dict[str, dict] = field(default_factory=dict)  # leaf -> {values|gen, params}
    uniforms: dict[str, Any] = field(default_factory=dict)
    expect: dict[str, Any] = field(default_factory=dict)
    compare: tuple[CompareEntry, ...] = ()
    xfail: dict[str, str] = field(default_factory=dict)  # executor id -> reason
    not_run: dict[str, str] = field(default_factory=dict)  # executor id -> reason
    extra: dict[str, Any] = field(default_factory=dict)  # kind-specific keys (cbuffer, image)

    def executor_ids(self) -> list[str]:
        """The executors this case runs on: 'numpy-<dtype>' per dtype, then 'gl', 'glslang'."""
        out: list[str] = []
        for e in self.executors:
            if e == "numpy":
                out += [f"numpy-{d}" for d in self.dtypes]
            else:
                out.append(e)
        return out

    def reason_for(self, table: dict[str, str], executor_id: str) -> str | None:
        """The entry of `xfail`/`not_run` for an executor id: exact id first, then its family."""
        if executor_id in table:
            return table[executor_id]
        return table.get(executor_id.split("-", 1)[0])


class _Header:
    """The header text with a map back to file positions, for diagnostics."""

    def __init__(self, path: str, text: str) -> None:
        self.file = SourceFile(path, text)
        self.lines: list[str] = []
        self.cols: list[int] = []  # column (1-based) in the file where the TOML line starts
        for line in text.split("\n"):
            s = line.lstrip()
            if not s.startswith("//"):
                break
            body = s[2:]
            skip = len(line) - len(s) + 2
            if body.startswith(" "):
                body, skip = body[1:], skip + 1
            self.lines.append(body)
            self.cols.append(skip + 1)

    def span(self, line: int, col: int = 1, length: int = 1) -> Span:
        """Span of TOML (line, col), both 1-based, in the case file."""
        line = max(1, min(line, max(len(self.lines), 1)))
        base = self.cols[line - 1] if self.lines else 1
        return Span(self.file, line, base + col - 1, length)

    def find(self, key: str, table: str | None = None) -> Span:
        """Best-effort position of `key` (inside `[table]` when given) for a diagnostic."""
        start = 0
        if table is not None:
            pat = re.compile(r"^\s*\[\[?\s*" + re.escape(table).replace(r"\.", r"\s*\.\s*")
                             + r"\s*\]\]?")
            for i, ln in enumerate(self.lines):
                if pat.match(ln):
                    start = i
                    break
        kpat = re.compile(r'^\s*"?' + re.escape(key) + r'"?\s*=')
        for i in range(start, len(self.lines)):
            m = kpat.match(self.lines[i])
            if m:
                col = len(self.lines[i]) - len(self.lines[i].lstrip()) + 1
                return self.span(i + 1, col, len(key))
        if table is not None and start:
            return self.span(start + 1, 1, len(self.lines[start].strip()))
        return self.span(1)


class _Checker:
    def __init__(self, header: _Header) -> None:
        self.h = header

    def fail(self, message: str, span: Span | None = None) -> CompileError:
        return CompileError([Diagnostic("error", message, span or self.h.span(1))])

    def expect_type(self, value, types, key: str, table: str | None, what: str):
        if not isinstance(value, types) or (isinstance(value, bool) and bool not in _tuple(types)):
            raise self.fail(f"'{key}' must be {what}", self.h.find(key.rsplit(".", 1)[-1], table))
        return value

    def unknown(self, d: dict, allowed: set[str], table: str | None) -> None:
        for k in d:
            if k not in allowed:
                where = f" in [{table}]" if table else ""
                known = ", ".join(sorted(allowed))
                raise self.fail(f"unknown key '{k}'{where} (known: {known})",
                                self.h.find(k, table))


class HeaderValueError(ValueError):
    """A header value found wrong only when the case runs (an input the function lacks, an
    oracle file that is missing): `key` in `[table]` locates it for the diagnostic."""

    def __init__(self, message: str, key: str, table: str | None = None) -> None:
        super().__init__(message)
        self.key = key
        self.table = table


def render_header_error(path: str, exc: HeaderValueError) -> str:
    """`FILE:LINE:COL: error: ...` with the header line and a caret, like a load error."""
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except OSError:
        return f"{path}: error: {exc}"
    h = _Header(path, text)
    return Diagnostic("error", str(exc), h.find(exc.key, exc.table)).render()


def _tuple(t) -> tuple:
    return t if isinstance(t, tuple) else (t,)


def cases_root(path: str) -> str | None:
    """The `conformance/cases` folder above `path`, if there is one."""
    d = os.path.dirname(os.path.abspath(path))
    while True:
        if os.path.basename(d) == "cases" and os.path.basename(os.path.dirname(d)) == \
                "conformance":
            return d
        parent = os.path.dirname(d)
        if parent == d:
            return None
        d = parent


def case_id(path: str) -> str:
    root = cases_root(path)
    rel = os.path.relpath(os.path.abspath(path), root) if root else os.path.basename(path)
    return rel[:-5].replace(os.sep, "/") if rel.endswith(".hlsl") else rel.replace(os.sep, "/")


def load_case(path: str) -> Case:
    """Read and check one case file; errors are `CompileError`s pointing into the header."""
    try:
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise CompileError([Diagnostic("error", f"cannot read case '{path}': {exc}", None)]) \
            from None
    return parse_case(path, text)


def parse_case(path: str, text: str) -> Case:
    h = _Header(path, text)
    c = _Checker(h)
    if not h.lines:
        raise c.fail("a case file must open with a '//' comment block holding its TOML header "
                     "(see docs/conformance.md)", Span(h.file, 1, 1))
    try:
        doc = tomllib.loads("\n".join(h.lines))
    except tomllib.TOMLDecodeError as exc:
        m = re.search(r"\(at line (\d+), column (\d+)\)", str(exc))
        msg = re.sub(r"\s*\(at line \d+, column \d+\)", "", str(exc))
        if m:
            span = h.span(int(m.group(1)), int(m.group(2)))
        else:  # "at end of document": the last header line
            span = h.span(len(h.lines), len(h.lines[-1]) + 1)
        raise c.fail(f"bad TOML header: {msg}", span) from None
    c.unknown(doc, _TOP, None)
    kind = doc.get("kind", "function")
    if kind not in KINDS:
        raise c.fail(f"'kind' must be one of {', '.join(KINDS)}, not '{kind}'", h.find("kind"))
    description = c.expect_type(doc.get("description", ""), str, "description", None, "a string")
    source_path = os.path.abspath(path)
    if "source" in doc:
        src = c.expect_type(doc["source"], str, "source", None, "a path string")
        source_path = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), src))
        if not os.path.isfile(source_path):
            raise c.fail(f"source file '{src}' not found (paths are relative to the case file)",
                         h.find("source"))
    function = doc.get("function")
    if kind == "function":
        if function is None:
            raise c.fail("a function case needs 'function = \"NAME\"'", h.span(1))
        c.expect_type(function, str, "function", None, "a string")
    defines = c.expect_type(doc.get("defines", {}), dict, "defines", None, "a table")
    defines = {str(k): str(v) for k, v in defines.items()}
    tags = tuple(_strings(c, doc, "tags"))
    lanes = c.expect_type(doc.get("lanes", DEFAULT_LANES), int, "lanes", None, "an integer")
    if not 1 <= lanes <= 1 << 20:
        raise c.fail("'lanes' must be between 1 and 1048576", h.find("lanes"))
    seed = c.expect_type(doc.get("seed", 0), int, "seed", None, "an integer")
    dtypes = tuple(_strings(c, doc, "dtypes", ["float32"]))
    for d in dtypes:
        if d not in DTYPES:
            raise c.fail(f"unknown dtype '{d}' (known: {', '.join(DTYPES)})", h.find("dtypes"))
    # Image cases compare GL with NumPy; the witness runs functions as compute shaders only.
    default_exec = ["numpy", "gl"] if kind == "image" else list(EXECUTORS)
    executors = tuple(_strings(c, doc, "executors", default_exec))
    for e in executors:
        if e not in EXECUTORS:
            raise c.fail(f"unknown executor '{e}' (known: {', '.join(EXECUTORS)})",
                         h.find("executors"))
    fp = doc.get("fp", "d3d")
    if fp not in ("d3d", "ieee"):
        raise c.fail("'fp' must be 'd3d' or 'ieee'", h.find("fp"))
    stable = doc.get("stable", False)
    if not isinstance(stable, bool):
        raise c.fail("'stable' must be true or false", h.find("stable"))
    fast = doc.get("fast", [])
    try:
        from hlslc.passes.fast import parse_names

        fast = parse_names(fast) if isinstance(fast, list) and \
            all(isinstance(x, str) for x in fast) else None
    except ValueError as exc:
        raise c.fail(str(exc), h.find("fast")) from None
    if fast is None:
        raise c.fail("'fast' must be a list of rewrite names", h.find("fast"))
    denormals = doc.get("denormals", "either")
    if denormals not in ("either", "exact"):
        raise c.fail("'denormals' must be 'either' or 'exact'", h.find("denormals"))
    inputs = _inputs(c, doc.get("inputs", {}))
    cross = tuple(_strings(c, doc, "cross"))
    for name in cross:
        if name not in inputs:
            raise c.fail(f"'cross' names '{name}', which is not an input", h.find("cross"))
    uniforms = c.expect_type(doc.get("uniforms", {}), dict, "uniforms", None, "a table")
    expect = _expect(c, doc.get("expect", {}), kind)
    compare = _compare(c, doc.get("compare", []))
    known_ids = {"numpy", "gl", "glslang"} | {f"numpy-{d}" for d in DTYPES}
    tables = {}
    for tname in ("xfail", "not_run"):
        t = c.expect_type(doc.get(tname, {}), dict, tname, None, "a table of executor = reason")
        for k, v in t.items():
            if k not in known_ids:
                raise c.fail(f"[{tname}] key '{k}' is not an executor (known: "
                             f"{', '.join(sorted(known_ids))})", h.find(k, tname))
            if not isinstance(v, str) or not v.strip():
                raise c.fail(f"[{tname}] {k} needs a reason string", h.find(k, tname))
        tables[tname] = dict(t)
    if expect.get("agree"):
        ref = expect.get("reference", "numpy-float64")
        fam = ref.split("-", 1)[0]
        if fam in executors and (fam != "numpy" or ref.split("-", 1)[1] in dtypes):
            # judged against itself, it could never fail
            raise c.fail(f"the reference executor '{ref}' of 'agree = true' is also one of the "
                         "case's executors; drop it from 'dtypes'/'executors' or pick another",
                         c.h.find("reference", "expect"))
    extra = {k: doc[k] for k in ("cbuffer", "poison", "vs", "ps", "size", "scene") if k in doc}
    if "textures" in doc or "samplers" in doc:  # hlslc.conform.textures checks them
        from hlslc.conform.textures import check_header

        try:
            extra.update(check_header(doc))
        except HeaderValueError as exc:
            raise c.fail(str(exc), h.find(exc.key, exc.table)) from None
    if kind == "image":
        for k in ("vs", "ps"):
            if k not in extra:
                raise c.fail(f"an image case needs '{k} = \"ENTRY\"'", h.span(1))
    return Case(
        id=case_id(path), path=os.path.abspath(path), kind=kind, description=description,
        source_path=source_path, function=function, profile=doc.get("profile"),
        defines=defines, tags=tags, lanes=lanes, seed=seed, dtypes=dtypes,
        executors=executors, fp=fp, stable=stable, fast=fast, denormals=denormals, cross=cross,
        inputs=inputs,
        uniforms=dict(uniforms),
        expect=expect, compare=compare, xfail=tables["xfail"], not_run=tables["not_run"],
        extra=extra)


def _strings(c: _Checker, doc: dict, key: str, default=None) -> list[str]:
    v = doc.get(key, [] if default is None else default)
    if not isinstance(v, list) or not all(isinstance(s, str) for s in v):
        raise c.fail(f"'{key}' must be a list of strings", c.h.find(key))
    return v


def _inputs(c: _Checker, table) -> dict[str, dict]:
    c.expect_type(table, dict, "inputs", None, "a table of [inputs.NAME] tables")
    out = {}
    for name, spec in table.items():
        tname = f"inputs.{name}" if "." not in name else f'inputs."{name}"'
        if not isinstance(spec, dict):
            raise c.fail(f"input '{name}' must be a table ([inputs.{name}] with 'values' or "
                         "'gen')", c.h.find(name, "inputs"))
        if ("values" in spec) == ("gen" in spec):
            raise c.fail(f"input '{name}' needs exactly one of 'values' or 'gen'",
                         c.h.find(name, tname))
        if "gen" in spec:
            gen = spec["gen"]
            if gen not in GENERATORS:
                raise c.fail(f"unknown generator '{gen}' (known: {', '.join(sorted(GENERATORS))})",
                             c.h.find("gen", tname))
            allowed = _INPUT | GENERATORS[gen].params
            c.unknown(spec, allowed, tname)
        else:
            c.unknown(spec, _INPUT, tname)
            if not isinstance(spec["values"], list) or not spec["values"]:
                raise c.fail(f"input '{name}': 'values' must be a non-empty list (one entry a "
                             "lane)", c.h.find("values", tname))
        out[name] = dict(spec)
    return out


def _expect(c: _Checker, table, kind: str) -> dict:
    c.expect_type(table, dict, "expect", None, "a table")
    c.unknown(table, _EXPECT, "expect")
    if kind != "function":
        return dict(table)
    modes = [k for k in ("oracle", "values", "agree") if k in table]
    if len(modes) != 1:
        raise c.fail("[expect] needs exactly one of 'oracle', 'values' or 'agree = true'",
                     c.h.find("expect") if "expect" in c.h.lines else c.h.span(1))
    if "oracle" in table:
        o = table["oracle"]
        if not isinstance(o, str) or ":" not in o:
            raise c.fail("'oracle' must be \"module:function\" or \"file.py:function\"",
                         c.h.find("oracle", "expect"))
    if "values" in table and not isinstance(table["values"], dict):
        raise c.fail("[expect] 'values' must be a table output = [per-lane values]",
                     c.h.find("values", "expect"))
    if "agree" in table and table["agree"] is not True:
        raise c.fail("'agree' can only be true", c.h.find("agree", "expect"))
    ref = table.get("reference", "numpy-float64")
    if ref not in {"gl", "glslang"} | {f"numpy-{d}" for d in DTYPES}:
        raise c.fail(f"unknown reference executor '{ref}'", c.h.find("reference", "expect"))
    return dict(table)


def _compare(c: _Checker, entries) -> tuple[CompareEntry, ...]:
    if not isinstance(entries, list):
        raise c.fail("compare rules are written as [[compare]] tables", c.h.find("compare"))
    out = []
    for e in entries:
        c.unknown(e, _COMPARE, "compare")
        if "rule" not in e or "source" not in e:
            raise c.fail("every [[compare]] needs 'rule' and 'source' (where the tolerance "
                         "comes from)", c.h.find("rule", "compare"))
        try:
            rule = parse_rule(e["rule"])
        except RuleError as exc:
            raise c.fail(str(exc), c.h.find("rule", "compare")) from None
        out.append(CompareEntry(str(e.get("output", "*")), str(e.get("executor", "*")), rule,
                                str(e["source"])))
    return tuple(out)


def find_cases(paths: list[str]) -> list[str]:
    """Case files under `paths` (files or folders), sorted, deduplicated."""
    found: set[str] = set()
    for p in paths:
        if os.path.isdir(p):
            for d, _dirs, files in os.walk(p):
                for f in files:
                    if f.endswith(".hlsl"):
                        found.add(os.path.abspath(os.path.join(d, f)))
        else:
            found.add(os.path.abspath(p))
    return sorted(found)
