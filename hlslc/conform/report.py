"""Conformance reports: the terminal summary, the JSON report and the static HTML report.

Stage: conformance (output).  Input is the list of `runner.CaseResult`s of one run.

* `print_failures` / `print_summary`: every failing result with its details and the command
  that reruns it alone; a table of counts per executor and status; and a line per case on
  which executors disagree, naming those that meet the expectation and those that miss it
  (`disagreement_lines`; the JSON's `agreement`, the HTML's list and row notes say the same).
* `write_reports(results, dir)`: `conformance.json` (schema `SCHEMA`, documented in
  docs/conformance.md) and `index.html` (one row per case, a cell per executor, sortable by
  worst error; image cases link GL, NumPy and diff-heat-map PNGs written to `images/`).

Invariants: the JSON holds only JSON values (non-finite numbers become null), keys in a fixed
order; the HTML is one self-contained file (inline CSS and a few lines of JS to sort) plus
the PNGs; nothing here re-runs or re-judges anything.
"""

from __future__ import annotations

import datetime
import html
import json
import math
import os
import sys

from hlslc.conform.runner import FAILING

SCHEMA = "hlslc-conform/1"
STATUSES = ("pass", "fail", "xfail", "xpass", "error", "not_run")


def print_failures(results, file=None) -> None:
    out = file or sys.stdout
    for r in results:
        if r.status not in FAILING:
            continue
        first = r.message.splitlines()[0] if r.message else ""
        print(f"{r.status.upper()}: {r.case_id} [{r.executor}]: {first}", file=out)
        for line in r.message.splitlines()[1:12]:
            print(f"    {line}", file=out)
        for d in r.details:
            print(f"    {d}", file=out)
        print(f"    rerun: {r.rerun()}", file=out)


EXECUTOR_ORDER = ("numpy-float16", "numpy-float32", "numpy-float64", "gl", "glslang")


def _exec_key(e: str) -> int:
    return EXECUTOR_ORDER.index(e) if e in EXECUTOR_ORDER else len(EXECUTOR_ORDER)


def counts(results) -> dict[str, dict[str, int]]:
    """{executor: {status: count}}, executors in EXECUTOR_ORDER."""
    table: dict[str, dict[str, int]] = {}
    for r in sorted(results, key=lambda r: _exec_key(r.executor)):
        row = table.setdefault(r.executor, dict.fromkeys(STATUSES, 0))
        row[r.status] += 1
    return table


def print_summary(results, header_errors: int = 0, file=None) -> None:
    out = file or sys.stdout
    table = counts(results)
    width = max([len("executor")] + [len(e) for e in table])
    print(f"{'executor':<{width}}  " + "  ".join(f"{s:>7}" for s in STATUSES), file=out)
    for e, row in table.items():
        print(f"{e:<{width}}  " + "  ".join(f"{row[s]:>7}" for s in STATUSES), file=out)
    disagreements = disagreement_lines(results)
    if disagreements:
        print(f"executors disagree on {len(disagreements)} cases (which meet the expectation, "
              "which miss it):", file=out)
        for line in disagreements:
            print(f"  {line}", file=out)
    n_cases = len({r.case_id for r in results})
    bad = sum(1 for r in results if r.status in FAILING)
    secs = sum(r.seconds for r in results)
    tail = f", {header_errors} bad case files" if header_errors else ""
    print(f"{n_cases} cases, {len(results)} runs, {bad} failing{tail} ({secs:.1f} s of work)",
          file=out)


def _num(x) -> float | None:
    return x if isinstance(x, (int, float)) and math.isfinite(x) else None


def agreement(rs) -> dict:
    """Which executors met the expectation and which did not (for disagreements)."""
    ran = [r for r in rs if r.status in ("pass", "fail", "xfail", "xpass")]
    ok = [r.executor for r in ran if r.status in ("pass", "xpass")]
    bad = [r.executor for r in ran if r.status in ("fail", "xfail")]
    return {"meets_expectation": ok, "misses_expectation": bad,
            "disagree": bool(ok) and bool(bad)}


def disagreement_lines(results) -> list[str]:
    """One line per case on which executors disagree: 'case: meets A, B; misses C (xfail)'."""
    by_case: dict[str, list] = {}
    for r in results:
        by_case.setdefault(r.case_id, []).append(r)
    lines = []
    for cid in sorted(by_case):
        rs = sorted(by_case[cid], key=lambda r: _exec_key(r.executor))
        if agreement(rs)["disagree"]:
            meets = [r.executor for r in rs if r.status in ("pass", "xpass")]
            misses = [f"{r.executor} ({r.status})" for r in rs if r.status in ("fail", "xfail")]
            lines.append(f"{cid}: meets {', '.join(meets)}; misses {', '.join(misses)}")
    return lines


def to_json(results, *, seed: int, header_errors=()) -> dict:
    by_case: dict[str, list] = {}
    for r in results:
        by_case.setdefault(r.case_id, []).append(r)
    cases = []
    for cid, rs in by_case.items():
        r0 = rs[0]
        cases.append({
            "id": cid, "path": os.path.relpath(r0.path), "kind": r0.kind, "tags": list(r0.tags),
            "agreement": agreement(rs),
            "results": [{
                "executor": r.executor, "status": r.status, "message": r.message,
                "lanes": r.lanes, "seed": r.seed, "seconds": round(r.seconds, 4),
                "worst_ulp": _num(r.worst_ulp), "worst_ratio": _num(r.worst_ratio),
                "rerun": r.rerun(), "details": list(r.details),
                "outputs": [{
                    "output": v.output, "rule": v.rule, "source": v.source, "passed": v.passed,
                    "compared": v.compared, "failed": v.failed,
                    "worst_ulp": _num(v.worst_ulp), "worst_ratio": _num(v.worst_ratio),
                    "first_bad_lanes": list(v.first_bad)} for v in r.verdicts],
                "images": dict(r.artifacts.get("png", {})),
            } for r in rs],
        })
    return {
        "schema": SCHEMA,
        "created": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "seed": seed,
        "summary": {"cases": len(by_case), "runs": len(results),
                    "failing": sum(1 for r in results if r.status in FAILING),
                    "by_executor": counts(results)},
        "header_errors": list(header_errors),
        "cases": cases,
    }


_CSS = """
body{font:14px system-ui,sans-serif;margin:1.5em}table{border-collapse:collapse}
td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top}th{cursor:pointer;background:#eee}
.pass{background:#d9f2d9}.fail,.error,.xpass{background:#f7c6c6}.xfail{background:#f3e7b3}
.not_run{background:#e6e6e6}details{font-size:12px}pre{white-space:pre-wrap;margin:2px}
img{image-rendering:pixelated;width:192px;border:1px solid #999}
"""

_JS = """
function sortBy(col,num){const t=document.getElementById('cases');const rows=[...t.tBodies[0].rows];
const dir=t.dataset.col==col&&t.dataset.dir=='1'?-1:1;t.dataset.col=col;t.dataset.dir=dir;
rows.sort((a,b)=>{let x=a.cells[col].dataset.v??a.cells[col].innerText,
y=b.cells[col].dataset.v??b.cells[col].innerText;if(num){x=parseFloat(x);y=parseFloat(y)}
return (x>y?1:x<y?-1:0)*dir});rows.forEach(r=>t.tBodies[0].appendChild(r))}
"""


def _cell(r) -> str:
    esc = html.escape
    parts = [f"<b>{esc(r.status)}</b>"]
    if r.worst_ulp == r.worst_ulp:
        parts.append(f" {r.worst_ulp:.3g} ulp")
    body = []
    if r.message:
        body.append(f"<pre>{esc(r.message[:2000])}</pre>")
    for v in r.verdicts:
        body.append(f"<pre>{esc(v.output)}: {esc(v.rule)} ({esc(v.source)}): "
                    f"{v.failed}/{v.compared} bad</pre>")
    for d in r.details:
        body.append(f"<pre>{esc(d)}</pre>")
    if r.status in FAILING:
        body.append(f"<pre>rerun: {esc(r.rerun())}</pre>")
    for label, src in r.artifacts.get("png", {}).items():
        body.append(f"<figure><img src='{esc(src)}' alt='{esc(label)}'>"
                    f"<figcaption>{esc(label)}</figcaption></figure>")
    ratio = r.worst_ratio if math.isfinite(r.worst_ratio) else 1e300
    details = f"<details><summary>details</summary>{''.join(body)}</details>" if body else ""
    return (f"<td class='{r.status}' data-v='{ratio:.6g}'>{''.join(parts)}{details}</td>")


def to_html(results, doc: dict) -> str:
    esc = html.escape
    executors = sorted({r.executor for r in results}, key=_exec_key)
    by_case: dict[str, dict] = {}
    for r in results:
        by_case.setdefault(r.case_id, {})[r.executor] = r
    head = "".join(f"<th onclick='sortBy({i + 4},1)'>{esc(e)}</th>"
                   for i, e in enumerate(executors))
    rows = []
    for cid, per in by_case.items():
        any_r = next(iter(per.values()))
        worst = max((r.worst_ratio for r in per.values()), default=0.0)
        worst_v = worst if math.isfinite(worst) else 1e300
        bad = any(r.status in FAILING for r in per.values())
        cells = "".join(_cell(per[e]) if e in per else "<td>-</td>" for e in executors)
        dis = agreement(list(per.values()))
        note = ""
        if dis["disagree"]:
            note = (f"<br><small>meets: {esc(', '.join(dis['meets_expectation']))}; misses: "
                    f"{esc(', '.join(dis['misses_expectation']))}</small>")
        rows.append(f"<tr><td>{esc(cid)}{note}</td><td>{esc(' '.join(any_r.tags))}</td>"
                    f"<td data-v='{int(bad)}'>{'FAIL' if bad else 'ok'}</td>"
                    f"<td data-v='{worst_v:.6g}'>{_ratio_text(worst)}</td>{cells}</tr>")
    s = doc["summary"]
    lines = disagreement_lines(results)
    dis_html = (f"<details><summary>executors disagree on {len(lines)} cases (which meet the "
                "expectation, which miss it)</summary><pre>"
                + esc("\n".join(lines)) + "</pre></details>") if lines else ""
    return f"""<!doctype html><html><head><meta charset='utf-8'><title>hlslc conformance</title>
<style>{_CSS}</style><script>{_JS}</script></head><body>
<h1>hlslc conformance</h1>
<p>{s['cases']} cases, {s['runs']} runs, {s['failing']} failing; seed {doc['seed']};
{esc(doc['created'])}. Worst = worst ratio of error to tolerance over a case's runs (above 1
fails). Click a column to sort; a cell's details hold rules, sources, failing lanes and the
rerun command.</p>{dis_html}
<table id='cases'><thead><tr><th onclick='sortBy(0,0)'>case</th><th onclick='sortBy(1,0)'>tags
</th><th onclick='sortBy(2,1)'>result</th><th onclick='sortBy(3,1)'>worst</th>{head}</tr></thead>
<tbody>{''.join(rows)}</tbody></table></body></html>
"""


def _ratio_text(x: float) -> str:
    return "inf" if not math.isfinite(x) else f"{x:.3g}"


def write_reports(results, out_dir: str, *, seed: int, header_errors=()) -> str:
    """Write conformance.json, index.html and the image PNGs; returns the HTML path."""
    from hlslc.conform.kinds import write_artifacts

    os.makedirs(out_dir, exist_ok=True)
    results = [write_artifacts(r, out_dir) for r in results]
    doc = to_json(results, seed=seed, header_errors=header_errors)
    with open(os.path.join(out_dir, "conformance.json"), "w", encoding="utf-8") as fh:
        json.dump(doc, fh, indent=1)
        fh.write("\n")
    path = os.path.join(out_dir, "index.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(to_html(results, doc))
    return path
