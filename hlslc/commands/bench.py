"""`hlslc bench`: run benchmarks of `hlslc.bench` and write their report into docs/.

Stage: commands, over `hlslc.bench`.  Each named benchmark (default: all, in BENCHMARKS
order) writes its section to OUT/bench/NAME.md as soon as it finishes, then OUT/performance.md
is rebuilt from every section present.  Invariants: an unknown name is a usage error before
anything runs; a benchmark that cannot run here (`BenchUnavailable`) is a usage error naming
what to install, after the sections already measured were written.
"""

from __future__ import annotations

import os
import sys

from hlslc.bench import BENCHMARKS, REPO_ROOT, BenchUnavailable, write_report
from hlslc.commands.common import UsageError, resolve


def cmd_bench(args) -> int:
    names = args.which or list(BENCHMARKS)
    unknown = [n for n in names if n not in BENCHMARKS]
    if unknown:
        raise UsageError(f"unknown benchmark {', '.join(unknown)} "
                         f"(known: {', '.join(BENCHMARKS)})")
    out = args.out or os.path.join(REPO_ROOT, "docs")
    sections = os.path.join(out, "bench")
    os.makedirs(sections, exist_ok=True)
    for name in names:
        print(f"bench: running {name} ...", file=sys.stderr)
        try:
            target = BENCHMARKS[name]
            extra = {"corpus": args.corpus} if name == "corpus" else {}
            text = resolve(target if ":" in target else f"{target}:run")(quick=args.quick,
                                                                         **extra)
        except BenchUnavailable as exc:
            raise UsageError(str(exc)) from exc
        with open(os.path.join(sections, f"{name}.md"), "w", encoding="utf-8") as fh:
            fh.write(text.rstrip() + "\n")
        print(text)
    write_report(out)
    return 0
