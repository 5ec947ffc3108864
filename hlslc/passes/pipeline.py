"""The one place that runs the IR -> IR passes between the front end and a writer.

Stage: passes.  `prepare(module, target)` takes a checked module as `hlslc.front.lower` built it
and returns the module a writer for `target` ('glsl' or 'numpy') emits plainly: every D3D rule
the target does not have natively is decomposed (`passes.legalize`, driven by the target's
capability declaration, see `capabilities`), so a writer maps IR primitives to text and nothing
else.  Both writers' entry points call `prepare`; nothing else runs passes before a writer.

Adding a pass: write it as a function `Module -> Module` in its own module under `passes/`
(it must keep every invariant of `hlslc.ir.nodes`), then add one entry to the list built in
`_passes` at the point of the order where it belongs (rewrites that only reshape for a writer
go after `legalize`).  The verifier (`hlslc.ir.verify`) then checks the module after it
whenever verification is on.

The meaning-changing rewrites a user opts into (`--stable`, `--fast=...`) are applied once, by
whoever holds the user's options (the commands, `load_function` of both runtimes, the
conformance executors), through `user_rewrites` -- before the writers' own `prepare`, so
their output is legalized like any other IR.

Verification: with `HLSLC_VERIFY=1` in the environment (the test suite's conftest sets it) or
`verify=True`, `hlslc.ir.verify.verify_module` runs on the input and after every pass, and a
broken invariant raises `VerifyError` naming the pass.  It is off on the user's hot path.

Invariants: `prepare` never mutates its input (IR nodes are frozen); it is deterministic; the
same (module, target, options) always gives an equal module.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable

from hlslc.ir import nodes as ir

TARGETS = ("glsl", "numpy")

# Where each target declares what it has natively: a module with a `NATIVE` mapping
# (intrinsic or D3D-op name -> the target's own spelling).  Imported on first use, so the
# passes import no backend at load time.
_CAPABILITY_MODULES = {"glsl": "hlslc.back.glsl_expr", "numpy": "hlslc.back.numpy_expr"}

Pass = Callable[[ir.Module], ir.Module]


def capabilities(target: str) -> frozenset[str]:
    """The names (intrinsics and D3D ops, see `hlslc.ir.intrinsics`) `target` has natively
    with exactly the D3D semantics."""
    if target not in _CAPABILITY_MODULES:
        raise ValueError(f"target must be one of {', '.join(TARGETS)}, not {target!r}")
    return frozenset(importlib.import_module(_CAPABILITY_MODULES[target]).NATIVE)


def _has_resources(module: ir.Module) -> bool:
    """Whether `module` declares a resource or has a function taking one (what the resource
    passes of `passes.resource_args` work on; without either they change nothing)."""
    from hlslc.ir.types import is_resource

    return bool(module.resources) or any(
        is_resource(p.var.type) for f in module.functions for p in f.sig.params)


def _support_names() -> frozenset[str]:
    """What `resource_args.check_support` asks a target for: every resource method and
    derivative (fwidth expands into ddx and ddy).  A target with all of them natively needs
    no check."""
    from hlslc.ir.intrinsics import QUAD_INTRINSICS, RESOURCE_METHODS

    return frozenset(RESOURCE_METHODS) | (frozenset(QUAD_INTRINSICS) - {"fwidth"}) | {"ddx"}


def verifying() -> bool:
    return os.environ.get("HLSLC_VERIFY") == "1"


def user_rewrites(module: ir.Module, *, stable: bool = False, fast=()) -> ir.Module:
    """`module` with the opt-in rewrites applied: `stable` the `--stable` guards
    (`passes.stable`), then `fast` (names, or a string "pow,rsqrt") the `--fast` rewrites
    (`passes.fast`).  Neither runs twice: callers apply them once, before `prepare`."""
    if stable:
        from hlslc.passes.stable import stabilize

        module = stabilize(module)
    if fast:
        from hlslc.passes.fast import rewrite

        module = rewrite(module, fast.split(",") if isinstance(fast, str) else tuple(fast))
    return module


def _passes(target: str, discard_flag: ir.Var | None = None,
            module: ir.Module | None = None) -> list[tuple[str, Pass]]:
    """The passes for `target`; given the `module` they will run on, the resource passes are
    left out when it has no resource (they would return it unchanged)."""
    from hlslc.passes.legalize import legalize

    native = capabilities(target)
    out: list[tuple[str, Pass]] = []
    if module is None or _has_resources(module):
        # Resources passed to functions: one clone per distinct tuple of globals (both
        # writers bind textures, samplers and buffers by global name).
        from hlslc.passes.resource_args import specialize_resource_args

        out.append(("resource_args", specialize_resource_args))
    if module is None or not _support_names() <= native:
        from hlslc.passes.resource_args import check_support

        out.append(("resource_support", lambda m: check_support(m, native, target)))
    if target == "glsl" and (module is None or _has_resources(module)):
        from hlslc.passes.resource_args import constant_offsets

        out.append(("texel_offsets", constant_offsets))
    if target == "glsl":
        # GLSL passes aggregates by value: reading a uniform array in place instead of
        # copying it into a parameter is what keeps the lights loop cheap on GL.  (NumPy
        # holds uniforms as lane-invariant values, so a copy costs it nothing per lane.)
        from hlslc.passes.uniform_args import specialize_uniform_args

        out.append(("uniform_args", specialize_uniform_args))
    if discard_flag is not None:
        # A per-lane run with no stage to discard from (the GL compute wrapper).
        from hlslc.passes.discard import lower_discard

        out.append(("discard", lambda m: lower_discard(m, discard_flag)))
    if target == "glsl":
        # GLSL has no integer or bool matrices: they become arrays of row vectors (R3).
        from hlslc.passes.int_matrices import lower_int_matrices

        out.append(("int_matrices", lower_int_matrices))
    out.append(("legalize", lambda m: legalize(m, native)))
    if target == "glsl":
        # C-style loops have no condition prelude; reshape the loops that need one.
        from hlslc.passes.loop_forms import lower_loop_forms

        out.append(("loop_forms", lower_loop_forms))
    return out


def prepare(module: ir.Module, target: str, *, verify: bool | None = None,
            discard_flag: ir.Var | None = None) -> ir.Module:
    """`module` rewritten for `target`'s writer (see the module docstring).  `discard_flag`
    (a static bool from `passes.discard.flag_var`) asks for `discard` to be lowered to
    setting that flag and returning, for a per-lane run that has no pixel to discard."""
    check = verifying() if verify is None else verify
    if check:
        from hlslc.ir.verify import verify_module

        verify_module(module, after="lowering")
    for name, run in _passes(target, discard_flag, module):
        module = run(module)
        if check:
            verify_module(module, after=name)
    return module


def specialize(module: ir.Module, values: dict, *, verify: bool | None = None,
               pow: bool = False) -> ir.Module:
    """`module` specialized to uniforms a scene fixes (`values`, as `passes.fold` takes them):
    constant-count loops unrolled, calls inlined, the values folded in, dead locals removed
    -- the last two repeated while they change something.  Exact (see each pass); runs
    before `prepare`, which the writers call as always.  `pow=True` then rewrites each `pow`
    whose exponent became a constant (`passes.const_pow`): not exact, within the bound that
    module derives (the scene renderers ask for it)."""
    from hlslc.passes.dce import eliminate_dead_locals
    from hlslc.passes.fold import fold_uniforms
    from hlslc.passes.inline import inline_calls
    from hlslc.passes.unroll import unroll_loops

    check = verifying() if verify is None else verify
    if check:
        from hlslc.ir.verify import verify_module

    steps: list[tuple[str, Pass]] = [("unroll", unroll_loops), ("inline", inline_calls)]
    again: list[tuple[str, Pass]] = [("fold", lambda m: fold_uniforms(m, values)),
                                     ("dce", eliminate_dead_locals)]
    for _ in range(8):  # removing a dead copy can make a read foldable; 2 rounds usually
        start = module
        for name, run in steps + again:
            module = run(module)
            if check:
                verify_module(module, after=name)
        steps = []
        if module is start or module == start:  # (a round may rebuild equal nodes)
            break
    if pow:
        from hlslc.passes.const_pow import rewrite_pow

        module = rewrite_pow(module)
        if check:
            verify_module(module, after="const_pow")
    return module
