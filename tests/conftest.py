"""Shared test fixtures.

GL tests (marker `gl`) need a real OpenGL 4.3 context through EGL.  When none can be made they
*fail* -- CI must run them -- unless HLSLC_ALLOW_NO_GL=1 is set, which CI never sets.
Hypothesis runs with a fixed seed (reported in the header) so a CI failure can be replayed.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

HYPOTHESIS_SEED = 20261213

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)
settings.register_profile("dev", deadline=None, print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else os.environ.get("HYPOTHESIS_PROFILE", "dev"))


def pytest_report_header(config):
    profile = "ci (derandomized)" if os.environ.get("CI") else "dev"
    return f"hlslc: hypothesis profile {profile}, seed {HYPOTHESIS_SEED}"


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
        if "gl" in item.keywords and "gl_context" not in getattr(item, "fixturenames", ()):
            item.fixturenames.append("gl_context")
