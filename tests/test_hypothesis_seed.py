"""The seed a run prints replays it (tests/conftest.py's Hypothesis seeding).

A property test that records what it draws is run in a child pytest under the suite's own
conftest with `HYPOTHESIS_SEED=7`: it must draw exactly what Hypothesis's `@seed(7)` draws in
this process, and the header must name the seed.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from hypothesis import given, seed, settings
from hypothesis import strategies as st

CONFTEST = Path(__file__).with_name("conftest.py")

DRAWING_TEST = """\
import os

from hypothesis import given, settings, strategies as st


@settings(max_examples=8, database=None)
@given(st.integers(0, 10**9))
def test_draw(x):
    with open(os.environ["DRAWN"], "a") as fh:
        fh.write(f"{x}\\n")
"""


def _child_draws(tmp_path: Path, **env: str) -> tuple[list[int], str]:
    shutil.copy(CONFTEST, tmp_path / "conftest.py")
    (tmp_path / "test_draw.py").write_text(DRAWING_TEST)
    drawn = tmp_path / "drawn.txt"
    child_env = {k: v for k, v in os.environ.items()
                 if k not in ("CI", "HYPOTHESIS_SEED", "HYPOTHESIS_PROFILE")}
    child_env.update(env, DRAWN=str(drawn))
    r = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-o",
                        "addopts=", "test_draw.py"], cwd=tmp_path, env=child_env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    return [int(x) for x in drawn.read_text().split()], r.stdout


def test_a_printed_seed_replays_the_run(tmp_path):
    """`HYPOTHESIS_SEED=N` draws what Hypothesis's own `@seed(N)` draws (the same examples
    every time; without the seed a developer's run draws fresh ones)."""
    expected = []

    @seed(7)
    @settings(max_examples=8, database=None, derandomize=False)
    @given(st.integers(0, 10**9))
    def draw(x):
        expected.append(x)

    draw()
    got, header = _child_draws(tmp_path, HYPOTHESIS_SEED="7")
    assert "hlslc: hypothesis seed 7 (replay: HYPOTHESIS_SEED=7 pytest ...)" in header
    assert len(got) == 8 and got == expected
