"""pytest collects every conformance case file as test items: one per (case, executor).

`pytest conformance/ -k pow` runs the cases whose id, tags or executor match; each item calls
`hlslc.conform.runner.run_case` -- the same unit `hlslc conform` runs -- and fails on `fail`,
`xpass` (a strict xfail that passed) and `error`, reports `xfail` as xfailed and `not_run` as
skipped with the header's reason.  A case file whose header is wrong is one failing item
showing the `FILE:LINE:COL: error:` diagnostic.

GL and glslang items are marked `gl`.  When no GL context (or no glslangValidator /
spirv-cross) exists they *fail*, as the GL tests do, unless HLSLC_ALLOW_NO_GL=1.
The run seed is HLSLC_CONFORM_SEED (default 0), printed in the header so a failure replays.
"""

from __future__ import annotations

import os

import pytest

SEED = int(os.environ.get("HLSLC_CONFORM_SEED", "0"))


def pytest_report_header(config):
    return f"hlslc conformance: run seed {SEED} (HLSLC_CONFORM_SEED)"


def pytest_collect_file(parent, file_path):
    if file_path.suffix == ".hlsl" and "cases" in file_path.parts:
        return CaseFile.from_parent(parent, path=file_path)
    return None


class CaseFile(pytest.File):
    def collect(self):
        from hlslc.conform.case import load_case
        from hlslc.diagnostics import CompileError

        try:
            case = load_case(str(self.path))
        except CompileError as exc:
            yield HeaderError.from_parent(self, name="header", message=str(exc))
            return
        for executor in case.executor_ids():
            item = CaseItem.from_parent(self, name=f"{self.path.stem}[{executor}]", case=case,
                                        executor=executor)
            if executor in ("gl", "glslang") or case.kind == "image":
                item.add_marker(pytest.mark.gl)
            item.extra_keyword_matches.update(case.tags)
            yield item


class HeaderError(pytest.Item):
    def __init__(self, *, message: str, **kw) -> None:
        super().__init__(**kw)
        self.message = message

    def runtest(self) -> None:
        raise CaseFailure(self.message)

    def repr_failure(self, excinfo):
        return str(excinfo.value)

    def reportinfo(self):
        return self.path, 0, "case header"


class CaseFailure(Exception):
    pass


class CaseItem(pytest.Item):
    def __init__(self, *, case, executor: str, **kw) -> None:
        super().__init__(**kw)
        self.case = case
        self.executor = executor

    def runtest(self) -> None:
        from hlslc.conform.runner import run_case

        r = run_case(self.case, self.executor, SEED)
        if r.status == "error" and " unavailable: " in r.message and \
                os.environ.get("HLSLC_ALLOW_NO_GL") == "1":
            pytest.skip(f"{r.message} (HLSLC_ALLOW_NO_GL=1)")
        if r.status == "xfail":
            pytest.xfail(r.message)
        if r.status == "not_run":
            pytest.skip(f"not_run: {r.message}")
        if r.status != "pass":
            lines = [f"{r.status}: {r.message}", *r.details, f"rerun: {r.rerun()}"]
            raise CaseFailure("\n".join(lines))

    def repr_failure(self, excinfo):
        if isinstance(excinfo.value, CaseFailure):
            return str(excinfo.value)
        return super().repr_failure(excinfo)

    def reportinfo(self):
        return self.path, 0, f"{self.case.id} [{self.executor}]"
