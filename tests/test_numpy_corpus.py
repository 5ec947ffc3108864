"""Every function of every valid front-end corpus program runs on the NumPy backend.

For each tests/corpus/ok program (compiled with its `// ARGS:` line), every function is
loaded and evaluated over a few lanes of deterministic pseudo-random inputs of its parameter
types with zero uniforms, at float32 in d3d mode and at float64 in ieee mode; the outputs must
have the contract's keys and shapes.  A runaway loop counts as a failure (the iteration limit
is lowered here so one cannot stall the suite).  Values are checked elsewhere (intrinsics,
divergence, reference); this is the breadth test.
"""

from __future__ import annotations

import shlex
from pathlib import Path

import numpy as np
import pytest

from hlslc.compiler import Options, compile_file
from hlslc.run import contract, np_rt
from hlslc.run.np import load_function

OK_DIR = Path(__file__).parent / "corpus" / "ok"
PROGRAMS = sorted(OK_DIR.glob("*.hlsl"))


def _options(path: Path) -> Options:
    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    args = shlex.split(first[len("// ARGS:"):]) if first.startswith("// ARGS:") else []
    opts = Options()
    it = iter(args)
    for a in it:
        if a == "-E":
            opts.entry = next(it)
        elif a == "-T":
            opts.profile = next(it)
        elif a == "-D":
            name, eq, value = next(it).partition("=")
            opts.defines[name] = value if eq else None
        elif a == "-I":
            opts.include_dirs.append(str(path.parent / next(it)))
    return opts


def _inputs(sig, n: int, seed: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    out = {}
    for key, t in contract.input_leaves(sig):
        shape = (n,) + contract.leaf_shape(t)
        kind = contract.leaf_kind(t)
        if kind.is_float:
            out[key] = rng.uniform(-1, 1, shape)
        elif kind.value == "bool":
            out[key] = rng.integers(0, 2, shape).astype(bool)
        else:
            out[key] = rng.integers(0, 4, shape).astype(np.int32 if kind.value == "int"
                                                        else np.uint32)
    return out


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_corpus_program_runs(path, monkeypatch):
    monkeypatch.setattr(np_rt, "LOOP_LIMIT", 4096)
    monkeypatch.chdir(path.parent)
    module = compile_file(path.name, _options(path)).module
    names = list(dict.fromkeys(f.sig.name for f in module.functions))
    assert names, "a corpus program with no function"
    for name in names:
        for dtype, fp in (("float32", "d3d"), ("float64", "ieee")):
            ev = load_function(module, name, dtype=dtype, fp=fp)
            n = 5 if contract.input_leaves(ev.signature) else 1  # no inputs: one lane
            out = ev(_inputs(ev.signature, n, seed=len(name)))
            for key, t in contract.output_leaves(ev.signature):
                assert out[key].shape == (n,) + contract.leaf_shape(t), key


def test_corpus_is_there():
    assert len(PROGRAMS) >= 15
