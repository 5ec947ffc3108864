"""`hlslc eval`: run one function of a shader over a batch of lanes, on either backend.

Stage: commands, over the runtimes.  Reads IN.npz (and U.npz) under the shared contract
(`hlslc.run.contract`), compiles FILE, evaluates -F FUNCTION with `--backend numpy|gl`, and
writes OUT.npz.  Invariants: nothing the user gave is overwritten silently (an existing -o
needs --force, and -o may never name an input file); bad NPZ content is an `hlslc: error:`
with exit status 1, never a traceback; `--time` reports the best of K evaluations only
(compilation and file I/O excluded) as the line `contract.format_timing` makes.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
import zipfile

import numpy as np

from hlslc.commands.common import UsageError, fast_from_args, options_from_args
from hlslc.diagnostics import CompileError, Diagnostic
from hlslc.run import contract


def _fail(message: str) -> CompileError:
    return CompileError([Diagnostic("error", message, None)])


def _same_file(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.abspath(a) == os.path.abspath(b)


def load_npz(path: str, what: str) -> dict[str, np.ndarray]:
    """The arrays of an NPZ file (pickles refused); any problem is a clean error."""
    try:
        with np.load(path, allow_pickle=False) as data:
            if not isinstance(data, np.lib.npyio.NpzFile):
                raise _fail(f"{what} file '{path}' is a .npy array, not an .npz archive")
            return {key: data[key] for key in data.files}
    except CompileError:
        raise
    except FileNotFoundError:
        raise _fail(f"cannot open {what} file '{path}': no such file") from None
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise _fail(f"cannot read {what} file '{path}': {exc}") from None


def write_npz(path: str, arrays: dict[str, np.ndarray]) -> None:
    """Write atomically: a temporary file in the same folder, then a rename."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".hlslc-", suffix=".npz", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **{k: np.ascontiguousarray(v) for k, v in arrays.items()})
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _load_backend(name: str):
    if name == "numpy":
        from hlslc.run.np import load_function
    else:
        from hlslc.run.gl import load_function
    return load_function


def cmd_eval(args) -> int:
    from hlslc.compiler import compile_file

    if args.repeat < 1:
        raise UsageError("--repeat must be at least 1")
    for given, what in ((args.inputs, "inputs"), (args.uniforms, "uniforms"),
                        (args.file, "source")):
        if given is not None and os.path.exists(args.output) and _same_file(given, args.output):
            raise _fail(f"-o '{args.output}' is the {what} file; refusing to overwrite it")
    if os.path.exists(args.output) and not args.force:
        raise _fail(f"output file '{args.output}' exists (use --force to overwrite it)")
    options = options_from_args(args)
    compiled = compile_file(args.file, options)
    compiled.diagnostics.print()
    module = compiled.module
    if module.function(args.function) is None:
        known = ", ".join(dict.fromkeys(f.sig.name for f in module.functions)) or "none"
        raise _fail(f"no function named '{args.function}' in '{args.file}' "
                    f"(functions: {known})")
    inputs = load_npz(args.inputs, "inputs")
    uniforms = load_npz(args.uniforms, "uniforms") if args.uniforms else {}
    inputs, resources = _resources(module, inputs, args)
    load_function = _load_backend(args.backend)
    kwargs = {"dtype": args.dtype, "stable": getattr(args, "stable", False),
              "fast": fast_from_args(args)}
    if args.backend == "numpy":
        kwargs["fp"] = args.fp
    elif args.fp != "d3d":
        raise UsageError("--fp ieee is a NumPy backend mode; the GL backend runs the driver's "
                         "own float rules")
    try:
        ev = load_function(module, args.function, **kwargs)
        best = float("inf")
        result = None
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            result = ev(inputs, uniforms, **resources)
            best = min(best, time.perf_counter() - t0)
    except ValueError as exc:
        raise _fail(str(exc)) from None
    except RuntimeError as exc:
        from hlslc.back.numpy import loop_span
        from hlslc.run.np_rt import LoopLimitError
        from hlslc.run.np_texture import QuadError

        if isinstance(exc, QuadError):
            raise _fail(f"function '{args.function}': {exc}") from None
        if not isinstance(exc, LoopLimitError):
            raise
        span = loop_span(module, exc.function, exc.loop)
        raise CompileError([Diagnostic("error", str(exc), span)]) from None
    if args.time:
        n = contract.lane_count(contract.check_inputs(ev.signature, inputs), ev.signature)
        print(contract.format_timing(n, best), file=sys.stderr)
    write_npz(args.output, result)
    return 0


def _resources(module, inputs: dict, args) -> tuple[dict, dict]:
    """(lane inputs, keyword arguments of the evaluator) -- the textures given in IN.npz as
    NAME.mip0, NAME.mip1, ... (+ NAME.format) or by --texture NAME=IMAGE[:FORMAT], structured
    buffers as record arrays named like the buffer, the sampler states of --samplers FILE,
    and --quads (docs/textures.md)."""
    from hlslc.run.np_texture import (
        declared_buffers,
        declared_textures,
        split_texture_inputs,
        texture_from_image,
    )

    kwargs: dict = {}
    if getattr(args, "quads", False):
        kwargs["quads"] = True
    try:
        inputs, textures = split_texture_inputs(module, inputs)
        for name in sorted(declared_buffers(module)):  # record arrays, by the buffer's name
            if name in inputs:
                textures[name] = inputs.pop(name)
        declared = declared_textures(module)
        for spec in getattr(args, "texture", None) or []:
            name, sep, rest = spec.partition("=")
            if not sep or not rest:
                raise UsageError(f"--texture takes NAME=IMAGE[:FORMAT], not '{spec}'")
            if name not in declared:
                known = ", ".join(declared) or "none"
                raise _fail(f"--texture: the shader has no texture named '{name}' "
                            f"(textures: {known})")
            path, fmt = rest, None  # R8G8B8A8_UNORM, or R32G32B32A32_FLOAT for .exr
            head, colon, tail = rest.rpartition(":")
            if colon and tail and "/" not in tail and not os.path.exists(rest):
                path, fmt = head, tail
            textures[name] = texture_from_image(name, declared[name], path, fmt)
    except ValueError as exc:
        raise _fail(str(exc)) from None
    resources: dict = dict(textures)
    if getattr(args, "samplers", None):
        from hlslc.texture.sampler import load_samplers

        resources.update(load_samplers(args.samplers))  # CompileError: FILE:LINE:COL
    if resources:
        kwargs["resources"] = resources
    return inputs, kwargs
