"""`hlslc conform`: select cases, run them on executors (in processes), summarize, report.

Stage: command.  `add_options(parser)` declares the options (imported by `hlslc.cli` when the
subcommand is named, so this module imports nothing heavy at the top); `cmd_conform(args)`
runs them and returns the exit code: 0 when every result passes (xfail and not_run count as
passing), 1 on a failure, an unexpected pass, an error or a bad case file, 2 on a bad command
line (`UsageError`).

Invariants: the selection is deterministic -- case files sorted by id, `--shard K/N` takes
every N-th of them starting at the K-th, so N shards cover every case exactly once whatever
machine runs them; results are printed and reported in (case, executor) order however many
workers ran them; every failing result prints the command that reruns it alone with its seed.
"""

from __future__ import annotations

import os
import sys

EXECUTOR_FAMILIES = ("numpy", "gl", "glslang")
DTYPES = ("float16", "float32", "float64")


def add_options(p) -> None:
    p.add_argument("paths", nargs="*", metavar="PATH",
                   help="case files or folders (default: conformance/cases)")
    p.add_argument("-k", dest="keywords", action="append", default=[], metavar="EXPR",
                   help="only cases whose id or a tag contains EXPR ('not EXPR' excludes); "
                        "repeat to select more")
    p.add_argument("--executor", dest="executors", default=None, metavar="E,...",
                   help="executors: numpy, gl, glslang, or ids like numpy-float16 "
                        "(default: each case's own list)")
    p.add_argument("--dtype", dest="dtype", choices=DTYPES, default=None,
                   help="run the NumPy executor in this dtype instead of each case's dtypes")
    p.add_argument("--fp", dest="fp", choices=("d3d", "ieee"), default=None,
                   help="the NumPy floating-point mode (default: each case's)")
    p.add_argument("--stable", action="store_true",
                   help="run every case with the --stable rewrites (docs/stability.md); the "
                        "glslang witness compiles the HLSL itself, so it is not run")
    p.add_argument("-j", dest="jobs", type=int, default=1, metavar="N",
                   help="worker processes (default 1)")
    p.add_argument("--shard", default=None, metavar="K/N",
                   help="run only the K-th of N deterministic slices of the cases")
    p.add_argument("--seed", type=int, default=0, metavar="S",
                   help="run seed mixed into every generator (default 0)")
    p.add_argument("--report", default=None, metavar="DIR",
                   help="write DIR/conformance.json and DIR/index.html")
    p.add_argument("--list", action="store_true", help="list the selected cases and exit")
    p.add_argument("--xfails", action="store_true",
                   help="list every [xfail] and [not_run] of the selected cases, with reasons")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _usage(msg: str):
    from hlslc.commands.common import UsageError

    return UsageError(msg)


def parse_shard(text: str | None) -> tuple[int, int] | None:
    if text is None:
        return None
    k, sep, n = text.partition("/")
    if not sep or not k.isdigit() or not n.isdigit() or not 1 <= int(k) <= int(n):
        raise _usage(f"--shard {text}: expected K/N with 1 <= K <= N, e.g. 2/4")
    return int(k), int(n)


def parse_executors(text: str | None) -> list[str] | None:
    if text is None:
        return None
    ids = [e.strip() for e in text.split(",") if e.strip()]
    known = set(EXECUTOR_FAMILIES) | {f"numpy-{d}" for d in DTYPES}
    for e in ids:
        if e not in known:
            raise _usage(f"--executor: unknown executor '{e}' (known: "
                         f"{', '.join(sorted(known))})")
    if not ids:
        raise _usage("--executor: give at least one executor")
    return ids


def matches(case, keywords: list[str]) -> bool:
    """-k: any positive keyword matches (all when none), and no 'not X' matches."""
    hay = [case.id, *case.tags]
    pos = [k for k in keywords if not k.startswith("not ")]
    neg = [k[4:].strip() for k in keywords if k.startswith("not ")]
    if any(n and any(n in h for h in hay) for n in neg):
        return False
    return not pos or any(any(k in h for h in hay) for k in pos)


def executors_for(case, wanted: list[str] | None, dtype: str | None) -> list[str]:
    ids = case.executor_ids()
    if dtype is not None:
        ids = [e for e in ids if not e.startswith("numpy-")]
        if "numpy" in case.executors:
            ids.insert(0, f"numpy-{dtype}")
    if wanted is None:
        return ids
    out = []
    for e in ids:
        if e in wanted or e.split("-", 1)[0] in wanted:
            out.append(e)
    for w in wanted:  # an explicit id the case does not list (e.g. numpy-float64 for a rerun)
        if w.startswith("numpy-") and w not in out and "numpy" in case.executors:
            out.append(w)
    return out


def select(paths: list[str], keywords: list[str], shard):
    """(cases, header errors) for the command line, sorted by id and sharded."""
    from hlslc.conform.case import find_cases, load_case
    from hlslc.diagnostics import CompileError

    if not paths:
        from hlslc import conformance_cases  # the cases installed with hlslc (or the checkout's)

        paths = ["conformance/cases" if os.path.isdir("conformance/cases")
                 else conformance_cases()]
        if not os.path.isdir(paths[0]):
            raise _usage("no PATH given and no conformance/cases folder here")
    for p in paths:
        if not os.path.exists(p):
            raise _usage(f"no such case file or folder: {p}")
    cases, errors = [], []
    for f in find_cases(paths):
        try:
            case = load_case(f)
        except CompileError as exc:
            errors.append(str(exc))
            continue
        if matches(case, keywords):
            cases.append(case)
    cases.sort(key=lambda c: (c.id, c.path))
    if shard is not None:
        k, n = shard
        cases = cases[k - 1::n]
    return cases, errors


STABLE_WITNESS = ("--stable is an IR pass of hlslc; the witness compiles the HLSL with "
                  "glslang's own front end, which has no such rewrite")


def with_stable(case):
    """`case` run with the --stable rewrites (the witness cannot apply them: not run)."""
    from hlslc.record import replace

    not_run = dict(case.not_run)
    not_run.setdefault("glslang", STABLE_WITNESS)
    return replace(case, stable=True, not_run=not_run)


def _work(item):
    """One case on its executors, in a worker process (one GL context per process)."""
    from hlslc.conform.case import load_case
    from hlslc.conform.runner import run_case
    from hlslc.record import replace

    path, executor_ids, seed, fp, stable = item
    case = load_case(path)
    if fp is not None:
        case = replace(case, fp=fp)
    if stable:
        case = with_stable(case)
    # What the command line changed about the case must be in the printed rerun line too.
    flags = (("--fp", fp) if fp is not None else ()) + (("--stable",) if stable else ())
    return [replace(run_case(case, e, seed), rerun_flags=flags) for e in executor_ids]


def run_all(cases, args, progress: bool):
    wanted = parse_executors(args.executors)
    items = [(c.path, executors_for(c, wanted, args.dtype), args.seed, args.fp,
              getattr(args, "stable", False)) for c in cases]
    items = [it for it in items if it[1]]
    total = sum(len(it[1]) for it in items)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total, unit="run", file=sys.stderr, dynamic_ncols=True,
                   disable=None, leave=False)
    results = []
    if args.jobs > 1 and len(items) > 1:
        import multiprocessing as mp

        # spawn: each worker makes its own GL context; nothing GL-related is inherited
        with mp.get_context("spawn").Pool(args.jobs) as pool:
            for rs in pool.imap_unordered(_work, items, chunksize=1):
                results += rs
                if bar is not None:
                    bar.update(len(rs))
    else:
        for it in items:
            rs = _work(it)
            results += rs
            if bar is not None:
                bar.update(len(rs))
    if bar is not None:
        bar.close()
    from hlslc.conform.report import _exec_key

    order = {c.path: i for i, c in enumerate(cases)}
    results.sort(key=lambda r: (order[r.path], _exec_key(r.executor)))
    return results


def cmd_conform(args) -> int:
    from hlslc.conform.report import print_failures, print_summary, write_reports
    from hlslc.conform.runner import FAILING

    if args.jobs < 1:
        raise _usage("-j must be at least 1")
    shard = parse_shard(args.shard)
    parse_executors(args.executors)
    cases, errors = select(args.paths, args.keywords, shard)
    for e in errors:
        print(e, file=sys.stderr)
    if args.xfails:
        for c in cases:
            for table, t in (("xfail", c.xfail), ("not_run", c.not_run)):
                for e, reason in t.items():
                    print(f"{c.id}\t{table}\t{e}\t{reason}")
        return 1 if errors else 0
    if args.list:
        for c in cases:
            print(f"{c.id}  [{', '.join(c.executor_ids())}]  {' '.join(c.tags)}")
        return 1 if errors else 0
    if not cases and not errors:
        print("hlslc: error: no case matched", file=sys.stderr)
        return 1
    results = run_all(cases, args, progress=not args.no_progress)
    print_failures(results)
    print_summary(results, header_errors=len(errors))
    if args.report:
        try:
            path = write_reports(results, args.report, seed=args.seed, header_errors=errors)
        except OSError as exc:
            print(f"hlslc: error: cannot write the report to '{args.report}': "
                  f"{exc.strerror or exc}", file=sys.stderr)
            return 1
        print(f"report: {path}")
    bad = errors or any(r.status in FAILING for r in results)
    return 1 if bad else 0
