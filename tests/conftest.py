"""Shared test fixtures: GL, test dependencies, and the Hypothesis seed.

GL tests (marker `gl`) need a real OpenGL 4.3 context through EGL.  When none can be made they
*fail* -- CI must run them -- unless HLSLC_ALLOW_NO_GL=1 is set, which CI never sets.

Test dependencies (the `test` extras such as slangpy and matplotlib, and the tools CI installs:
glslangValidator, spirv-cross) come through `need_module` / `need_tool`: under CI=true a
missing one is a failure; elsewhere it is a skip whose reason names it.

Hypothesis seeding, as the report header says for each run:
* `HYPOTHESIS_SEED=N pytest ...` seeds every property test with N (in CI too): the way to
  replay a run, since every run prints its seed;
* otherwise, under CI=true, runs are derandomized: each test's examples are fixed by the test
  itself, so a CI failure replays with `CI=true pytest ...`;
* otherwise (a developer's run) a fresh seed is drawn, printed, and used.
`pytest --hypothesis-seed=N` (Hypothesis's own option) wins over all three.
"""

from __future__ import annotations

import os
import random
import shutil

import pytest
from hypothesis import settings

# Every module a test prepares for a writer is checked by the IR verifier after lowering and
# after every pass (hlslc.passes.pipeline); off on the user's path.
os.environ.setdefault("HLSLC_VERIFY", "1")

_SEED_TEXT = os.environ.get("HYPOTHESIS_SEED")
HYPOTHESIS_SEED = int(_SEED_TEXT) if _SEED_TEXT else None
DERANDOMIZED = HYPOTHESIS_SEED is None and bool(os.environ.get("CI"))
if HYPOTHESIS_SEED is None and not DERANDOMIZED:
    HYPOTHESIS_SEED = random.SystemRandom().randrange(2**32)

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
settings.register_profile("dev", deadline=None, print_blob=True)
settings.load_profile("ci" if DERANDOMIZED else os.environ.get("HYPOTHESIS_PROFILE", "dev"))


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config):
    # Through Hypothesis's own option, which its plugin reads in its pytest_configure (after
    # this one): an explicit --hypothesis-seed on the command line is left alone.
    if HYPOTHESIS_SEED is not None and config.getoption("hypothesis_seed", None) is None:
        config.option.hypothesis_seed = str(HYPOTHESIS_SEED)


def pytest_report_header(config):
    given = config.getoption("hypothesis_seed", None)
    if DERANDOMIZED and given is None:
        return ("hlslc: hypothesis derandomized (CI=true): each test's examples are fixed by "
                "the test; replay with CI=true, or seed a run with HYPOTHESIS_SEED=N")
    return f"hlslc: hypothesis seed {given} (replay: HYPOTHESIS_SEED={given} pytest ...)"


def missing_dependency(what: str) -> None:
    """Fail (under CI=true, where every test dependency is installed) or skip, naming it."""
    if os.environ.get("CI"):
        pytest.fail(f"{what} is missing; it is a test dependency and CI installs it",
                    pytrace=False)
    pytest.skip(f"{what} is missing (a test dependency: under CI=true this fails)")


@pytest.fixture(scope="session")
def need_module():
    """`need_module("slangpy")`: the module of the test extras, imported."""

    def need(name: str):
        try:
            return __import__(name)
        except ImportError as exc:
            missing_dependency(f"Python package '{name}' ({exc})")

    return need


@pytest.fixture(scope="session")
def need_tool():
    """`need_tool("glslangValidator")`: the tool's path."""

    def need(name: str) -> str:
        path = shutil.which(name)
        if path is None:
            missing_dependency(f"tool '{name}' (not on PATH)")
        return path

    return need


@pytest.fixture(scope="session")
def gl_context():
    """A moderngl context on EGL, shared by the whole session."""
    try:
        from hlslc.run.gl import get_context

        return get_context()
    except Exception as exc:  # noqa: BLE001 -- any failure means no GL here
        if os.environ.get("HLSLC_ALLOW_NO_GL") == "1":
            pytest.skip(f"no OpenGL context (HLSLC_ALLOW_NO_GL=1): {exc}")
        pytest.fail(f"no OpenGL 4.3 context could be created: {exc}")


def pytest_collection_modifyitems(config, items):
    for item in items:
        # Only test functions have fixtures; other items (the conformance cases) that run on
        # GL make their context themselves, and fail the same way when there is none.
        names = getattr(item, "fixturenames", None)
        if "gl" in item.keywords and names is not None and "gl_context" not in names:
            names.append("gl_context")
