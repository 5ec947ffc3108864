"""`hlslc bench corpus --corpus DIR`: how much of a held-out shader corpus hlslc compiles.

Stage: benchmarks (a report, not a timing).  A corpus is a folder holding `manifest.toml`
and the shader files it names; the corpora themselves are kept outside the repository (they
are public code that no one here wrote, and the brief keeps such code out).  Each manifest
entry is one compilation as the shader's own application makes it::

    [[entry]]
    file = "Chapter 9 Texturing/Crate/Shaders/Default.hlsl"   # relative to the manifest
    entry = "PS"
    profile = "ps_5_0"                 # vs_*/ps_*/cs_* (hs/ds/gs entries are not listed)
    defines = ["FOG=1", "ALPHA_TEST"]  # optional, NAME or NAME=VALUE
    include_dirs = []                  # optional, relative to the manifest; the file's own
                                       # folder is always searched
    label = "alphaTestedPS"            # optional: the application's name for it
    scope = "out"                      # optional: "out" = uses what issue 11 does not list
    why = "wave intrinsics"            # optional: why it is out of scope

For every entry the runner (1) asks glslangValidator's own HLSL front end whether it accepts
the entry (`glslangValidator -D -e ENTRY -S STAGE -V`), the independent witness the issue's
ratios are taken over; (2) compiles it to GLSL in-process through `hlslc.compiler` and
`hlslc.back.glsl`, so an error in the input is a `CompileError` (its first line is the
failure's reason) and anything else is an internal error (the CLI's exit 3), counted apart;
(3) validates our GLSL with glslangValidator; (4) links it on GL (moderngl, EGL): a VS with a
fragment shader that reads nothing, a PS with a vertex shader writing exactly the PS's inputs
(its `in` declarations turned into `out`s), a CS alone.  An entry "passes" when all of 2-4
hold.  "Resource-free" means the preprocessed source declares no texture, sampler, buffer or
UAV object (a textual test over the type names, documented in the report).

Invariants: the report holds only counts, ratios and our own error messages, never shader
text; entries run in manifest order and the report is deterministic given the tools' answers;
one entry's failure (even an internal error) never stops the run.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
from collections import Counter

from hlslc.bench import BenchUnavailable, header
from hlslc.record import Record, field

GLSLANG = "glslangValidator"
_STAGE_OF = {"vs": ("vert", "vs"), "ps": ("frag", "ps"), "cs": ("comp", "cs")}
# Resource object types (HLSL keywords); an entry whose preprocessed text names one of these
# is not resource-free.
_RESOURCE_RE = re.compile(
    r"\b(?:RW|RasterizerOrdered)?(?:Texture(?:1D|2D|3D|Cube)(?:Array)?(?:MS(?:Array)?)?"
    r"|Buffer|StructuredBuffer|ByteAddressBuffer|AppendStructuredBuffer"
    r"|ConsumeStructuredBuffer|SamplerState|SamplerComparisonState|sampler(?:1D|2D|3D|CUBE)?"
    r"|texture|ConstantBuffer)\b")


class Entry(Record, frozen=False):
    """One manifest entry (paths absolute)."""

    file: str
    entry: str
    profile: str
    defines: dict[str, str | None] = field(default_factory=dict)
    include_dirs: list[str] = field(default_factory=list)
    label: str = ""
    scope: str = "in"
    why: str = ""
    rel: str = ""  # the file as the manifest names it


class Result(Record, frozen=False):
    """What happened to one entry."""

    entry: Entry
    glslang_hlsl: bool | None = None  # None: not asked (--no-glslang-hlsl)
    compiled: bool = False
    internal: bool = False
    reason: str = ""  # first line of our error (or internal error), or why GLSL/link failed
    glsl_valid: bool = False
    linked: bool | None = None  # None: no GL here
    resource_free: bool = True

    @property
    def passed(self) -> bool:
        return self.compiled and self.glsl_valid and self.linked is not False

    @property
    def stage(self) -> str:
        return self.entry.profile.split("_", 1)[0]


def load_manifest(corpus: str) -> list[Entry]:
    """The entries of CORPUS/manifest.toml, in order; a malformed manifest is a ValueError."""
    path = os.path.join(corpus, "manifest.toml")
    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    entries = []
    for i, raw in enumerate(data.get("entry", [])):
        try:
            defines: dict[str, str | None] = {}
            for d in raw.get("defines", []):
                name, eq, value = d.partition("=")
                defines[name] = value if eq else None
            entries.append(Entry(
                file=os.path.join(corpus, raw["file"]), entry=raw["entry"],
                profile=raw["profile"], defines=defines,
                include_dirs=[os.path.join(corpus, d) for d in raw.get("include_dirs", [])],
                label=raw.get("label", ""), scope=raw.get("scope", "in"),
                why=raw.get("why", ""), rel=raw["file"]))
        except (KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f"{path}: entry {i + 1}: missing or bad field {exc}") from exc
        if raw["profile"].split("_", 1)[0] not in _STAGE_OF:
            raise ValueError(f"{path}: entry {i + 1}: profile {raw['profile']!r} is not "
                             "vs_*/ps_*/cs_*")
    return entries


# --- one entry -------------------------------------------------------------------------------


def glslang_accepts_hlsl(e: Entry) -> bool:
    """glslangValidator's HLSL front end on the entry, as the reference compiler would see it."""
    stage = _STAGE_OF[e.profile.split("_", 1)[0]][0]
    cmd = [GLSLANG, "-D", "-V", "-e", e.entry, "-S", stage, "-o", os.devnull,
           "-I" + os.path.dirname(e.file)]
    cmd += ["-I" + d for d in e.include_dirs]
    cmd += [f"-D{k}" if v is None else f"-D{k}={v}" for k, v in e.defines.items()]
    cmd.append(e.file)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return False
    return proc.returncode == 0


def compile_entry(e: Entry):
    """(GlslShader or None, error first line, internal?) for one entry, in-process."""
    from hlslc.back.glsl import emit_glsl
    from hlslc.compiler import CompileError, Options, compile_file, stage_of_profile

    if stage_of_profile(e.profile) is None:
        return None, f"-T {e.profile}: a profile hlslc does not accept", False
    options = Options(defines=dict(e.defines), entry=e.entry, profile=e.profile,
                      include_dirs=[os.path.dirname(e.file), *e.include_dirs])
    try:
        compiled = compile_file(e.file, options)
        return emit_glsl(compiled.module), "", False
    except CompileError as exc:
        first = next((d for d in exc.diagnostics if d.severity == "error"), None)
        return None, (first.message if first is not None else "error"), False
    except RecursionError:
        return None, "internal error: RecursionError", True
    except Exception as exc:  # noqa: BLE001 -- the CLI's exit-3 boundary, counted apart
        text = str(exc).split("\n", 1)[0]
        return None, f"internal error: {type(exc).__name__}: {text}", True


def glsl_validates(source: str, stage: str) -> str:
    """'' when glslangValidator accepts our GLSL, else its first error line."""
    ext = _STAGE_OF[stage][0]
    with tempfile.TemporaryDirectory(prefix="hlslc-corpus-") as tmp:
        path = os.path.join(tmp, f"shader.{ext}")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write(source)
        proc = subprocess.run([GLSLANG, path], capture_output=True, text=True, timeout=60)
    if proc.returncode == 0:
        return ""
    for line in proc.stdout.splitlines():
        if line.startswith("ERROR:") and "compilation terminated" not in line:
            return "glslang: " + re.sub(r"^ERROR: [^:]*:\d+: ", "", line).strip()
    return "glslang rejected the GLSL"


_IN_DECL = re.compile(r"^(layout\s*\(\s*location\s*=\s*\d+\s*\)\s*(?:\w+\s+)*?)in(\s+.*;)\s*$")


def partner_source(shader, stage: str) -> str:
    """The other stage a link needs: a VS's fragment shader reads nothing and writes one
    colour; a PS's vertex shader writes gl_Position and every input the PS declares, each
    with the PS's own qualifiers."""
    if stage == "vs":
        return ("#version 430 core\nlayout(location = 0) out vec4 hlslc_corpus_colour;\n"
                "void main() { hlslc_corpus_colour = vec4(1.0); }\n")
    outs = []
    for line in shader.source.splitlines():
        m = _IN_DECL.match(line.strip())
        if m:
            outs.append(f"{m.group(1)}out{m.group(2)}")
    return "\n".join(["#version 430 core", *outs,
                      "void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }", ""])


def gl_links(ctx, shader, stage: str) -> str:
    """'' when the GL driver compiles and links the shader (with its partner), else why."""
    try:
        if stage == "cs":
            prog = ctx.compute_shader(shader.source)
        elif stage == "vs":
            prog = ctx.program(vertex_shader=shader.source,
                               fragment_shader=partner_source(shader, stage))
        else:
            prog = ctx.program(vertex_shader=partner_source(shader, stage),
                               fragment_shader=shader.source)
    except Exception as exc:  # noqa: BLE001 -- the driver's log is the reason
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        detail = next((ln for ln in lines if "error" in ln.lower()), lines[0] if lines else "")
        return f"GL: {detail}"[:200]
    prog.release()
    return ""


def _resource_free(e: Entry) -> bool:
    from hlslc.diagnostics import Diagnostics
    from hlslc.preprocess import preprocess
    from hlslc.source import read_source

    try:
        diags = Diagnostics()
        pre = preprocess(read_source(e.file, diags), defines=dict(e.defines), undefines=[],
                         include_dirs=[os.path.dirname(e.file), *e.include_dirs],
                         allow_any_include=False, cwd=os.getcwd(), diags=diags)
        text = pre.text
    except Exception:  # noqa: BLE001 -- a file we cannot preprocess: judge its raw text
        with open(e.file, encoding="latin-1") as fh:
            text = fh.read()
    return _RESOURCE_RE.search(text) is None


def run_entry(e: Entry, ctx=None, witness: bool = True) -> Result:
    result = Result(e, resource_free=_resource_free(e))
    if witness:
        result.glslang_hlsl = glslang_accepts_hlsl(e)
    shader, reason, internal = compile_entry(e)
    result.internal = internal
    if shader is None:
        result.reason = reason
        return result
    result.compiled = True
    stage = result.stage
    invalid = glsl_validates(shader.source, stage)
    if invalid:
        result.reason = invalid
        return result
    result.glsl_valid = True
    if ctx is not None:
        why = gl_links(ctx, shader, stage)
        result.linked = not why
        result.reason = why
    return result


def gl_context():
    """A GL 4.3 context, or None (the report then says the link step was not run)."""
    try:
        from hlslc.run.gl import get_context

        return get_context()
    except Exception:  # noqa: BLE001 -- no driver here: report it, do not fail
        return None


def run_corpus(corpus: str, *, gl: bool = True, witness: bool = True, progress=None):
    if shutil.which(GLSLANG) is None:
        raise BenchUnavailable("the corpus bench needs glslangValidator "
                               "(Debian: apt install glslang-tools)")
    entries = load_manifest(corpus)
    ctx = gl_context() if gl else None
    results = []
    for i, e in enumerate(entries):
        results.append(run_entry(e, ctx, witness))
        if progress is not None:
            progress(i + 1, len(entries), results[-1])
    return results


# --- the report ------------------------------------------------------------------------------


def _ratio(num: int, den: int) -> str:
    return f"{num}/{den} ({100.0 * num / den:.0f}%)" if den else "0/0 (-)"


def _group_reason(reason: str) -> str:
    return re.sub(r"\d+", "N", reason)


def summarize(name: str, results: list[Result], top: int = 12) -> str:
    """The Markdown section for one corpus: counts, ratios and the top failure reasons."""
    n = len(results)
    passed = [r for r in results if r.passed]
    accepted = [r for r in results if r.glslang_hlsl]
    in_scope = [r for r in accepted if r.entry.scope != "out"]
    free = [r for r in accepted if r.resource_free]
    internal = [r for r in results if r.internal]
    linked_run = any(r.linked is not None for r in results)
    by_stage = Counter(r.stage for r in results)
    stages = ", ".join(f"{by_stage[s]} {s.upper()}" for s in sorted(by_stage))
    lines = [f"### Corpus `{name}`", "",
             f"{n} entry points ({stages})"
             f"; passing = compiles, glslangValidator validates our GLSL"
             f"{', and it links on GL' if linked_run else ' (GL link not run: no driver)'}.",
             "", "| measure | count |", "| --- | --- |",
             f"| passing, of all entries | {_ratio(len(passed), n)} |"]
    if any(r.glslang_hlsl is not None for r in results):
        lines += [
            f"| glslang's HLSL front end accepts | {_ratio(len(accepted), n)} |",
            f"| passing, of the entries glslang accepts | "
            f"{_ratio(sum(r.passed for r in accepted), len(accepted))} |",
            f"| passing, of those glslang accepts and in scope of issue 11 | "
            f"{_ratio(sum(r.passed for r in in_scope), len(in_scope))} |",
            f"| passing, of the resource-free entries glslang accepts | "
            f"{_ratio(sum(r.passed for r in free), len(free))} |"]
    lines += [
        f"| compiled to GLSL | {_ratio(sum(r.compiled for r in results), n)} |",
        f"| GLSL valid (glslangValidator) | {_ratio(sum(r.glsl_valid for r in results), n)} |"]
    if linked_run:
        lines.append(f"| linked on GL | {_ratio(sum(bool(r.linked) for r in results), n)} |")
    lines += [f"| internal errors (exit 3) | {len(internal)} |",
              f"| resource-free entries | {sum(r.resource_free for r in results)} |", ""]
    reasons = Counter(_group_reason(r.reason) for r in results if not r.passed)
    if reasons:
        lines += ["Top failure reasons (our first error line; `glslang:`/`GL:` when our GLSL "
                  "was rejected):", "", "| entries | reason |", "| --- | --- |"]
        for reason, count in sorted(reasons.items(), key=lambda kv: (-kv[1], kv[0]))[:top]:
            lines.append(f"| {count} | {reason.replace('|', '/')} |")
        lines.append("")
    return "\n".join(lines)


def report(corpora: list[str], results_by: list[list[Result]]) -> str:
    parts = [header("Corpus: how much held-out public HLSL compiles"),
             "Written by `hlslc bench corpus --corpus DIR` (see `hlslc/bench/corpus.py`). "
             "The corpora are kept outside the repository; only these counts are. "
             "\"glslang accepts\" is glslangValidator's HLSL front end on the same entry, "
             "defines and includes (`-D -V -e ENTRY -S STAGE`). \"Resource-free\" means the "
             "preprocessed source names no texture, sampler, buffer or UAV type.\n"]
    for corpus, results in zip(corpora, results_by, strict=True):
        parts.append(summarize(os.path.basename(os.path.normpath(corpus)), results))
    return "\n".join(parts)


def run(quick: bool = False, corpus: list[str] | None = None) -> str:
    """The `hlslc bench` entry: `corpus` from `--corpus DIR` (repeatable) or $HLSLC_CORPUS
    (folders separated by ':')."""
    corpora = list(corpus or [d for d in os.environ.get("HLSLC_CORPUS", "").split(":") if d])
    if not corpora:
        raise BenchUnavailable("the corpus bench needs a corpus: --corpus DIR (a folder with "
                               "manifest.toml) or HLSLC_CORPUS=DIR[:DIR...]")
    for d in corpora:
        if not os.path.isfile(os.path.join(d, "manifest.toml")):
            raise BenchUnavailable(f"{d}: no manifest.toml there")

    def progress(i, n, r):
        mark = "ok" if r.passed else ("INTERNAL" if r.internal else "fail")
        print(f"  [{i}/{n}] {mark:8} {r.entry.rel} {r.entry.entry} {r.entry.label}",
              file=sys.stderr)

    results_by = [run_corpus(d, progress=progress) for d in corpora]
    return report(corpora, results_by)
