"""The witness executor: the case's HLSL through glslang + SPIRV-Cross, run on our GL context.

Stage: conformance (running).  Our NumPy and GL backends share one front end, so a lowering bug
makes them agree and both be wrong.  The witness shares none of that code: the harness writes
an HLSL compute entry point, `conform_main`, that reads each lane's inputs from a
`ByteAddressBuffer` (doubles from a `StructuredBuffer<double>`), calls the case's function and
stores its outputs the same way; glslangValidator's HLSL front end compiles source + entry to
SPIR-V (`-D -V -S comp --hlsl-offsets`), SPIRV-Cross turns that into GLSL 430, and the GL
driver runs it.

cbuffers: SPIRV-Cross first flattens each into a `uniform vec4 NAME[n]` array, which can hold
any offsets glslang chose; where it cannot (int/uint/bool beside floats, an array read whole
such as Luna's `gLights`), each stays a std140 uniform block, which SPIRV-Cross emits only when
std140 (with explicit offsets where needed) reproduces glslang's offsets exactly.  Either way
the bytes are those `hlslc.layout.pack_cbuffer` gives (the D3D layout, padding and anything
past its end poisoned), so where glslang places a member elsewhere, the witness reads the wrong
bytes: exactly the known bug, a case failure.

What the harness takes from our front end is only the function's *signature* (parameter types
and directions, to lay out the lane words: the same flat leaves and word order as
`hlslc.run.gl`, from `hlslc.run.contract`) and the cbuffer layouts (the expected bytes).  The
HLSL the witness compiles is the case's own text.

Textures and samplers: SPIRV-Cross combines each (texture, sampler) pair the HLSL uses into
one GLSL sampler, `SPIRV_Cross_Combined<texture><sampler>` (`...<texture>SPIRV_Cross_Dummy
Sampler` for Load / GetDimensions, which take no sampler), without a binding.  The witness
gives each a `layout(binding = k)` of its own (texture units 0, 1, ...; a sampler uniform
set through moderngl would be ignored for the shadow and cube-array types) and binds there
the same hlslc.texture Texture and SamplerDesc the other executors get, as GL objects made by
hlslc.texture.gl -- so the texels and sampler state are ours, the sampling code is not.
Buffers (structured, typed, raw) are not bound: a case that declares one is a
WitnessRejected naming it.

Invariants: the tools run once per distinct program -- their GLSL is cached under
`$HLSLC_CACHE_DIR` (default `~/.cache/hlslc/witness`) by the SHA-256 of the HLSL, defines,
included files, tool versions and `_RECIPE` -- and a program glslang rejects, or whose
cbuffers SPIRV-Cross can write in neither form, is a `WitnessRejected` (a case failure, which
a case may `xfail` with the reason), not an error of the harness.
"""

from __future__ import annotations

import hashlib
import os
import re
import subprocess
import tempfile
from collections.abc import Mapping
from typing import Any

import numpy as np

from hlslc.ir import nodes as ir
from hlslc.ir.printer import declarator
from hlslc.ir.types import Array, Matrix, ScalarKind, Type, Vector, array_base, scalar_of
from hlslc.run import contract

LOCAL_SIZE = 64
ENTRY = "conform_main"
# Lane buffers: 32-bit words for every kind but double, and typed buffers for doubles, since
# neither `asdouble` nor `asuint(double, out, out)` survives the tools: glslang has no
# three-argument asuint, and SPIRV-Cross writes the OpBitcast of asdouble as a bare `uvec2(..)`
# (no packDouble2x32), which the driver rejects.
IN_BUF, OUT_BUF = "conform_in", "conform_out"
IN_DBUF, OUT_DBUF = "conform_ind", "conform_outd"
_BINDINGS = {IN_BUF: 15, OUT_BUF: 7, IN_DBUF: 14, OUT_DBUF: 6}


class WitnessRejected(RuntimeError):
    """glslangValidator or spirv-cross refused the program (the message is theirs)."""


def cache_dir() -> str:
    d = os.environ.get("HLSLC_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "hlslc")
    return os.path.join(d, "witness")


def _kind(t: Type) -> ScalarKind:
    return scalar_of(array_base(t)).kind


def _count(t: Type) -> int:
    """Scalar components of a leaf (each one word, or one double)."""
    return int(np.prod(contract.leaf_shape(t), dtype=np.int64))


def _components(t: Type, lvalue: str) -> list[str]:
    """Component l-values of a numeric leaf in contract order (arrays, then rows, then cols)."""
    if isinstance(t, Array):
        return [c for i in range(t.length) for c in _components(t.element, f"{lvalue}[{i}]")]
    if isinstance(t, Matrix):
        return [f"{lvalue}[{r}][{c}]" for r in range(t.rows) for c in range(t.cols)]
    if isinstance(t, Vector):
        return [f"{lvalue}.{'xyzw'[i]}" for i in range(t.size)]
    return [lvalue]


def _load(kind: ScalarKind, at: str) -> str:
    if kind is ScalarKind.DOUBLE:
        return f"{IN_DBUF}[conform_idb + {at}]"
    raw = f"{IN_BUF}.Load((conform_ib + {at}) * 4)"
    return {ScalarKind.FLOAT: f"asfloat({raw})", ScalarKind.HALF: f"(half)asfloat({raw})",
            ScalarKind.INT: f"asint({raw})", ScalarKind.UINT: raw,
            ScalarKind.BOOL: f"({raw} != 0u)"}[kind]


def _store(kind: ScalarKind, at: str, expr: str) -> str:
    if kind is ScalarKind.DOUBLE:
        return f"    {OUT_DBUF}[conform_odb + {at}] = {expr};"
    val = {ScalarKind.FLOAT: f"asuint({expr})", ScalarKind.HALF: f"asuint((float){expr})",
           ScalarKind.INT: f"asuint({expr})", ScalarKind.UINT: f"({expr})",
           ScalarKind.BOOL: f"(({expr}) ? 1u : 0u)"}[kind]
    return f"    {OUT_BUF}.Store((conform_ob + {at}) * 4, {val});"


def _plan(leaves: list[tuple[str, Type]]) -> tuple[list[tuple[str, Type, int]], tuple[int, int]]:
    """Each leaf's offset in its lane's region -- counted in doubles for a double leaf, in
    32-bit words for any other -- and the lane's (words, doubles)."""
    out, size = [], [0, 0]
    for key, t in leaves:
        d = _kind(t) is ScalarKind.DOUBLE
        out.append((key, t, size[d]))
        size[d] += _count(t)
    return out, (size[0], size[1])


def _local(key: str, names: dict[str, str]) -> str:
    """'L.Strength' -> 'conform_a0.Strength' (the parameter's local plus the leaf's path)."""
    m = re.match(r"[A-Za-z_]\w*", key)
    return names[m.group(0)] + key[m.end():]


def entry_source(sig: ir.Signature) -> tuple[str, list, tuple, list, tuple]:
    """The HLSL compute entry calling `sig`, and the input/output plans (`_plan`)."""
    ins, in_size = _plan(contract.input_leaves(sig))
    outs, out_size = _plan(contract.output_leaves(sig))
    names = {p.var.name: f"conform_a{i}" for i, p in enumerate(sig.params)}
    names["return"] = "conform_ret"
    lines = ["", "// generated by hlslc conform (the glslang witness)",
             f"ByteAddressBuffer {IN_BUF} : register(t{_BINDINGS[IN_BUF]});",
             f"RWByteAddressBuffer {OUT_BUF} : register(u{_BINDINGS[OUT_BUF]});"]
    if in_size[1]:
        lines.append(f"StructuredBuffer<double> {IN_DBUF} : register(t{_BINDINGS[IN_DBUF]});")
    if out_size[1]:
        lines.append(f"RWStructuredBuffer<double> {OUT_DBUF} : register(u{_BINDINGS[OUT_DBUF]});")
    lines += [f"[numthreads({LOCAL_SIZE}, 1, 1)]",
              f"void {ENTRY}(uint3 conform_id : SV_DispatchThreadID)", "{"]
    for var, (words, doubles) in (("i", in_size), ("o", out_size)):
        lines.append(f"    uint conform_{var}b = conform_id.x * {max(words, 1)}u;")
        if doubles:
            lines.append(f"    uint conform_{var}db = conform_id.x * {doubles}u;")
    for p in sig.params:
        lines.append(f"    {declarator(p.var.type, names[p.var.name])};")
    for key, t, off in ins:
        kind = _kind(t)
        for k, comp in enumerate(_components(t, _local(key, names))):
            lines.append(f"    {comp} = {_load(kind, f'{off + k}u')};")
    call = f"{sig.name}({', '.join(names[p.var.name] for p in sig.params)})"
    if sig.return_type.hlsl != "void":
        lines.append(f"    {declarator(sig.return_type, 'conform_ret')} = {call};")
    else:
        lines.append(f"    {call};")
    for key, t, off in outs:
        kind = _kind(t)
        for k, comp in enumerate(_components(t, _local(key, names))):
            lines.append(_store(kind, f"{off + k}u", comp))
    lines.append("}")
    return "\n".join(lines) + "\n", ins, in_size, outs, out_size


def _tool_versions() -> str:
    try:
        r = subprocess.run(["glslangValidator", "--version"], capture_output=True, text=True,
                           timeout=30)
        return r.stdout.splitlines()[0] if r.stdout else ""
    except (OSError, subprocess.SubprocessError):
        return ""


_VERSIONS: list[str] = []
# Part of the cache key: a change of how the tools are driven must not be served old output.
_RECIPE = "glslangValidator -D -V -S comp --hlsl-offsets; spirv-cross 430 flat, else blocks"


_INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"([^"]+)"', re.M)


def _included_text(hlsl: str, folder: str, seen: set[str]) -> list[str]:
    """The text of every file `hlsl` includes (recursively, relative to `folder`): part of the
    cache key, so an edit of an included reference file is never served a stale translation."""
    out = []
    for name in _INCLUDE.findall(hlsl):
        path = os.path.normpath(os.path.join(folder, name))
        if path in seen or not os.path.isfile(path):
            continue
        seen.add(path)
        with open(path, encoding="utf-8", errors="replace") as fh:
            text = fh.read()
        out += [path, text, *_included_text(text, os.path.dirname(path), seen)]
    return out


def _spirv_cross(spv: str) -> str:
    """SPIR-V -> GLSL 430.  First with `--flatten-ubo` (each cbuffer a `uniform vec4 NAME[n]`:
    any byte offset glslang chose can be read that way); SPIRV-Cross refuses to flatten a block
    that mixes int/uint/bool with floats or whose arrays are read whole, and then the cbuffers
    stay uniform blocks, which SPIRV-Cross writes only when std140 (or std140 with explicit
    `offset`s, through GL_ARB_enhanced_layouts) reproduces glslang's offsets exactly.  Either
    way GL reads each member at the offset glslang gave it."""
    errors = []
    for flags in (["--flatten-ubo"], []):
        r = subprocess.run(["spirv-cross", "--version", "430", *flags, spv],
                           capture_output=True, text=True, timeout=60)
        if r.returncode == 0:
            return r.stdout
        msg = (r.stdout + r.stderr).strip()
        if msg not in errors:
            errors.append(msg)
    raise WitnessRejected("spirv-cross failed: " + "; without --flatten-ubo: ".join(errors))


def translate(hlsl: str, defines: Mapping[str, str], folder: str = ".") -> str:
    """HLSL (with `conform_main`) -> GLSL 430 through the two tools, cached by content.
    `folder` is where the HLSL came from: its `#include "..."` lines resolve there (`-I`)."""
    if not _VERSIONS:
        _VERSIONS.append(_tool_versions())
    dflags = [f"-D{k}={v}" if v != "" else f"-D{k}" for k, v in sorted(defines.items())]
    folder = os.path.abspath(folder)
    deps = _included_text(hlsl, folder, set())
    key = hashlib.sha256("\0".join([hlsl, *dflags, _VERSIONS[0], _RECIPE, *deps]).encode()
                         ).hexdigest()
    cdir = cache_dir()
    cached = os.path.join(cdir, key + ".comp")
    if os.path.isfile(cached):
        with open(cached, encoding="utf-8") as fh:
            return fh.read()
    with tempfile.TemporaryDirectory(prefix="hlslc-witness-") as tmp:
        src = os.path.join(tmp, "case.hlsl")
        spv = os.path.join(tmp, "case.spv")
        with open(src, "w", encoding="utf-8") as fh:
            fh.write(hlsl)
        r = subprocess.run(["glslangValidator", "-D", "-V", "-S", "comp", "-e", ENTRY,
                            "--hlsl-offsets", f"-I{folder}", *dflags, "-o", spv, src],
                           capture_output=True, text=True, timeout=60)
        if r.returncode != 0:
            msg = (r.stdout + r.stderr).replace(src, "case.hlsl").strip()
            raise WitnessRejected(f"glslangValidator rejected the program: {msg}")
        glsl = _spirv_cross(spv)
    os.makedirs(cdir, exist_ok=True)
    tmp_path = cached + f".{os.getpid()}.tmp"
    with open(tmp_path, "w", encoding="utf-8") as fh:
        fh.write(glsl)
    os.replace(tmp_path, cached)  # atomic: parallel workers may write the same entry
    return glsl


_NP = {ScalarKind.BOOL: np.uint32, ScalarKind.INT: np.int32, ScalarKind.UINT: np.uint32,
       ScalarKind.HALF: np.float32, ScalarKind.FLOAT: np.float32, ScalarKind.DOUBLE: np.float64}


class Witness:
    """A callable over lanes, as `hlslc.run.gl.Evaluator` (inputs, uniforms) -> outputs."""

    def __init__(self, case, source: str, module: ir.Module, sig: ir.Signature) -> None:
        from hlslc.layout import layout_module
        from hlslc.run.gl import get_context

        entry, self.ins, self.in_size, self.outs, self.out_size = entry_source(sig)
        self.signature = sig
        self.glsl = translate(source + entry, case.defines, os.path.dirname(case.source_path))
        self.layouts = layout_module(module)
        self.poison = int(case.extra.get("poison", 0xCD))
        self.glsl, self.combined = combined_samplers(self.glsl, module)
        self._gl_objects: dict = {}
        self.ctx = get_context()
        try:
            self.program = self.ctx.compute_shader(self.glsl)
        except Exception as exc:  # noqa: BLE001 -- the driver's compile log
            raise WitnessRejected(f"the GL driver rejected spirv-cross's GLSL: {exc}") from None
        self.bindings = {m.group(3): int(m.group(1)) for m in re.finditer(
            r"layout\(binding = (\d+), std430\) (readonly |writeonly )?buffer (\w+)", self.glsl)}
        # A cbuffer is either flattened (`uniform vec4 NAME[n];`) or a block (`uniform NAME {`).
        self.flat = {m.group(2): int(m.group(3)) for m in re.finditer(
            r"uniform (\w+) (\w+)\[(\d+)\];", self.glsl)}
        self.blocks = [m.group(1) for m in re.finditer(r"uniform (\w+)\s*\{", self.glsl)]

    def _glsl_name(self, cbuffer: str) -> str | None:
        """The name SPIRV-Cross gave a cbuffer (glslang calls `$Globals` `$Global`, and
        SPIRV-Cross turns `$` into `_`); None when it has none (nothing reads it)."""
        for name in (cbuffer, cbuffer.replace("$", "_"), cbuffer.replace("$Globals", "_Global")):
            if name in self.flat or name in self.blocks:
                return name
        return None

    def _uniform_bytes(self, uniforms: Mapping[str, Any]) -> dict[str, bytes]:
        """{GLSL name: the cbuffer's D3D bytes (`pack_cbuffer`, padding poisoned)}."""
        from hlslc.layout import pack_cbuffer

        owner = {m.name: lay.name for lay in self.layouts for m in lay.members}
        per: dict[str, dict] = {lay.name: {} for lay in self.layouts}
        for key, value in uniforms.items():
            base = re.match(r"[A-Za-z_]\w*", key).group(0)
            if base not in owner:
                raise ValueError(f"uniform '{key}' is not a cbuffer member")
            per[owner[base]][key] = value
        out = {}
        for lay in self.layouts:
            name = self._glsl_name(lay.name)
            if name is not None:
                out[name] = pack_cbuffer(lay, per[lay.name], poison=self.poison, partial=True)
        return out

    def _bind_uniforms(self, uniforms: Mapping[str, Any]) -> list:
        """Upload every cbuffer the program reads; returns the buffers to release after the
        run.  Bytes past the D3D size (glslang may place members beyond it) read poison."""
        buffers = []
        for binding, (name, data) in enumerate(self._uniform_bytes(uniforms).items()):
            if name not in self.program:  # the driver dropped an unused cbuffer
                continue
            u = self.program[name]
            if name in self.flat:
                # The driver may trim a flattened array after its last register in use.
                size = u.array_length * u.dimension * 4
                u.write((data + bytes([self.poison]) * size)[:size])
                continue
            u.binding = binding  # ours, not the register: unregistered cbuffers share 0
            data += bytes([self.poison]) * max(0, u.size - len(data))
            buf = self.ctx.buffer(data)
            buf.bind_to_uniform_block(binding)
            buffers.append(buf)
        return buffers

    def _bind_textures(self, resources: Mapping[str, Any] | None) -> None:
        """Each combined sampler's texture and sampler state on its unit."""
        from hlslc.texture.gl import GLSampler, GLTexture, bind
        from hlslc.texture.sampler import SamplerDesc

        resources = resources or {}
        for unit, tex_name, samp_name, count, shadow in self.combined:
            tex = resources.get(tex_name)
            if tex is None:
                raise ValueError(f"the witness needs texture '{tex_name}' (the case's "
                                 f"[textures.{tex_name}])")
            texes = tex if isinstance(tex, list) else [tex]
            desc = resources.get(samp_name) if samp_name else None
            if isinstance(desc, list):
                raise WitnessRejected(f"sampler array '{samp_name}' is not bound by the witness")
            if desc is None:
                desc = SamplerDesc(Filter="COMPARISON_MIN_MAG_MIP_LINEAR") if shadow else \
                    SamplerDesc()
            if len(texes) != count:
                raise ValueError(f"texture '{tex_name}' takes {count} texture(s)")
            for k, t in enumerate(texes):
                objs = []
                for value, make in ((t, GLTexture), (desc, GLSampler)):
                    key = (make.__name__, id(value))
                    hit = self._gl_objects.get(key)
                    if hit is None or hit[0] is not value:
                        hit = self._gl_objects[key] = (value, make(value))
                    objs.append(hit[1])
                bind(unit + k, *objs)

    def __call__(self, inputs: Mapping[str, np.ndarray],
                 uniforms: Mapping[str, Any] | None = None,
                 resources: Mapping[str, Any] | None = None) -> dict[str, np.ndarray]:
        arrays = contract.check_inputs(self.signature, inputs)
        if self.combined:
            self._bind_textures(resources)
        n = contract.lane_count(arrays, self.signature)
        groups = max(1, -(-n // LOCAL_SIZE))
        lanes = groups * LOCAL_SIZE
        # [words, doubles] per lane, as entry_source laid them out
        host = [np.zeros((lanes, max(self.in_size[0], 1)), np.uint32),
                np.zeros((lanes, max(self.in_size[1], 1)), np.float64)]
        for key, t, off in self.ins:
            kind = _kind(t)
            a = np.asarray(arrays[key])
            a = (a != 0).astype(np.uint32) if kind is ScalarKind.BOOL else a.astype(_NP[kind])
            d = kind is ScalarKind.DOUBLE
            host[d][:n, off:off + _count(t)] = a.reshape(n, -1).view(host[d].dtype)
        ubos = self._bind_uniforms(uniforms or {})
        ctx = self.ctx
        lane_bufs = {IN_BUF: ctx.buffer(host[0].tobytes()), IN_DBUF: ctx.buffer(host[1].tobytes()),
                     OUT_BUF: ctx.buffer(reserve=lanes * max(self.out_size[0], 1) * 4),
                     OUT_DBUF: ctx.buffer(reserve=lanes * max(self.out_size[1], 1) * 8)}
        try:
            for name, buf in lane_bufs.items():
                buf.bind_to_storage_buffer(self.bindings.get(name, _BINDINGS[name]))
            self.program.run(group_x=groups)
            raw = [np.frombuffer(lane_bufs[OUT_BUF].read(), np.uint32).reshape(lanes, -1)[:n],
                   np.frombuffer(lane_bufs[OUT_DBUF].read(), np.float64).reshape(lanes, -1)[:n]]
        finally:
            for b in (*lane_bufs.values(), *ubos):
                b.release()
        result = {}
        for key, t, off in self.outs:
            kind = _kind(t)
            chunk = np.ascontiguousarray(raw[kind is ScalarKind.DOUBLE][:, off:off + _count(t)])
            vals = chunk != 0 if kind is ScalarKind.BOOL else chunk.view(_NP[kind])
            result[key] = vals.reshape((n,) + contract.leaf_shape(t))
        return result


_COMBINED = re.compile(r"^uniform (\w+) (SPIRV_Cross_Combined(\w+?))(\[(\d+)\])?;$", re.M)
DUMMY_SAMPLER = "SPIRV_Cross_DummySampler"


def combined_samplers(glsl: str, module: ir.Module) -> tuple[str, list]:
    """SPIRV-Cross's GLSL with a `layout(binding = k)` on every combined sampler, and
    [(unit, texture name, sampler name or None, array count, shadow)] in declaration order.
    The combined name is `SPIRV_Cross_Combined` + texture + sampler, split here on the
    module's own texture and sampler names (the longest texture name that leaves a sampler)."""
    from hlslc.ir.types import Buffer, Sampler, Texture

    textures, samplers = [], {DUMMY_SAMPLER}
    for res in module.resources:
        base = array_base(res.var.type)
        if isinstance(base, Texture):
            textures.append(res.var.name)
        elif isinstance(base, Sampler):
            samplers.add(res.var.name)
        elif isinstance(base, Buffer):
            raise WitnessRejected(f"the witness binds textures and samplers only, not "
                                  f"'{res.var.name}' ({base.hlsl})")
    textures.sort(key=len, reverse=True)
    out: list = []
    unit = 0

    def decl(m: re.Match) -> str:
        nonlocal unit
        gtype, name, rest, count = m.group(1), m.group(2), m.group(3), int(m.group(5) or 1)
        tex = next((t for t in textures if rest.startswith(t) and rest[len(t):] in samplers),
                   None)
        if tex is None:
            raise WitnessRejected(f"cannot tell the texture and sampler of SPIRV-Cross's "
                                  f"combined sampler '{name}'")
        samp = rest[len(tex):]
        out.append((unit, tex, None if samp == DUMMY_SAMPLER else samp, count,
                    gtype.endswith("Shadow")))
        line = f"layout(binding = {unit}) {m.group(0)}"
        unit += count
        return line

    return _COMBINED.sub(decl, glsl), out


def load_witness(case, source: str, module: ir.Module, sig: ir.Signature) -> Witness:
    return Witness(case, source, module, sig)
