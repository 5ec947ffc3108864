"""Executors: the ways a conformance case's function is run over its lanes.

Stage: conformance (running).  An executor id names one way of running HLSL:

* `numpy-float16`, `numpy-float32`, `numpy-float64` -- our NumPy backend
  (`hlslc.run.np.load_function`) in that dtype and the case's fp mode;
* `gl` -- our GLSL on the OpenGL driver (`hlslc.run.gl.load_function`, float32), the
  cbuffers' padding filled with the case's `poison` byte (0xCD by default);
* `glslang` -- the witness: the same HLSL through glslangValidator's HLSL front end and
  SPIRV-Cross, on the same GL context (`hlslc.conform.witness`).  It shares none of our
  front end or backends, so it can see bugs on which our two backends agree.

Every executor takes the contract's flat input leaves (`hlslc.run.contract`) and returns the
flat output leaves.  `prepare` compiles once per (case, executor) and caches the result in the
process, so a `-j` worker or a pytest session pays each compilation once.

Invariant: the module a case compiles is the same for every executor (same source, defines
and profile), so a difference between executors is a difference of backends, not of inputs.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from hlslc.compiler import Options, compile_file, compile_source
from hlslc.ir import nodes as ir

ALL_IDS = ("numpy-float16", "numpy-float32", "numpy-float64", "gl", "glslang")

Run = Callable[[Mapping[str, np.ndarray], Mapping[str, Any]], dict[str, np.ndarray]]

_MODULES: dict[tuple, ir.Module] = {}
_PREPARED: dict[tuple, Run] = {}


class ExecutorUnavailable(RuntimeError):
    """The executor cannot run here (no GL context, tools not installed)."""


def input_dtype(executor_id: str) -> str:
    """The float dtype an executor reads its inputs in."""
    return executor_id.split("-", 1)[1] if executor_id.startswith("numpy-") else "float32"


def glslang_available() -> str | None:
    """None when glslangValidator and spirv-cross are on PATH, else what is missing."""
    missing = [t for t in ("glslangValidator", "spirv-cross") if shutil.which(t) is None]
    return ", ".join(missing) + " not installed" if missing else None


def _source_key(case, suffix: str) -> tuple:
    try:
        mtime = os.stat(case.source_path).st_mtime_ns
    except OSError:
        mtime = 0
    return (case.source_path, mtime, tuple(sorted(case.defines.items())), case.profile, suffix)


def case_source(case, suffix: str = "") -> str:
    """The HLSL a case runs: its source file, plus generated functions (`suffix`)."""
    with open(case.source_path, encoding="utf-8") as fh:
        return fh.read() + suffix


def compile_case(case, suffix: str = "") -> ir.Module:
    """The case's HLSL through our front end (cached per source, defines and profile)."""
    key = _source_key(case, suffix)
    module = _MODULES.get(key)
    if module is None:
        opts = Options(defines=dict(case.defines), profile=case.profile)
        if suffix:
            module = compile_source(case_source(case, suffix), case.source_path, opts).module
        else:
            module = compile_file(case.source_path, opts).module
        _MODULES[key] = module
    return module


def signature(case, function: str | None = None, suffix: str = "") -> ir.Signature:
    name = function or case.function
    module = compile_case(case, suffix)
    fn = module.function(name)
    if fn is None:
        known = ", ".join(f.sig.name for f in module.functions) or "none"
        raise ValueError(f"no function named '{name}' (functions: {known})")
    return fn.sig


def prepare(case, executor_id: str, function: str | None = None, suffix: str = "") -> Run:
    """A callable running a function of the case (its `function` unless named) on
    `executor_id`; `suffix` is HLSL appended to the source (generated readers).  Compiled once
    per process."""
    name = function or case.function
    poison = int(case.extra.get("poison", 0xCD))
    key = _source_key(case, suffix) + (name, executor_id, case.fp, case.stable, case.fast,
                                       poison)
    run = _PREPARED.get(key)
    if run is not None:
        return run
    if executor_id.startswith("numpy-"):
        from hlslc.run.np import load_function

        run = load_function(compile_case(case, suffix), name, dtype=input_dtype(executor_id),
                            fp=case.fp, stable=case.stable, fast=case.fast)
    elif executor_id == "gl":
        from hlslc.run.gl import GLUnavailable, load_function

        try:
            run = load_function(compile_case(case, suffix), name, stable=case.stable,
                                fast=case.fast, poison=poison)
        except GLUnavailable as exc:
            raise ExecutorUnavailable(str(exc)) from None
    elif executor_id == "glslang":
        missing = glslang_available()
        if missing:
            raise ExecutorUnavailable(missing)
        from hlslc.conform.witness import load_witness

        run = load_witness(case, case_source(case, suffix), compile_case(case, suffix),
                           signature(case, name, suffix))
    else:
        raise ValueError(f"unknown executor '{executor_id}' (known: {', '.join(ALL_IDS)})")
    if "textures" in case.extra or "samplers" in case.extra:
        from hlslc.conform.textures import with_resources

        run = with_resources(run, case, compile_case(case, suffix))
    _PREPARED[key] = run
    return run
