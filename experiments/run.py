"""One command per stage: ``python -m experiments.run --scale S --stage STAGE``.

    python -m experiments.run --scale alfred --stage train --budget-minutes 28
    python -m experiments.run --scale small --stage all --only 'et_s0*' 'lacma_s0*' 'replay*'
    python -m experiments.run --scale alfred --stage evaluate --dry-run   # the plan, no runs

Runs whose result file exists are skipped, runs with a checkpoint or partial output are
resumed (``--resume`` of the CLI), runs whose inputs are missing wait for an earlier stage.
Within ``--budget-minutes`` the run in flight is stopped cleanly (checkpoint / finished
chunks kept) and nothing new starts; the same command continues. Exit codes: 0 nothing failed
(some runs may still be blocked or stopped), 1 a run failed, 2 bad input.
"""

from __future__ import annotations

import argparse
import os
import sys

from experiments.plan import (ROOT, SCALES, STAGES, ExperimentError, Paths, build_plan,
                              select)
from experiments.execute import GRACE_S, MIN_START_S, planner_on_cpu


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m experiments.run",
                                description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scale", required=True, choices=sorted(SCALES))
    p.add_argument("--stage", required=True, choices=(*STAGES, "all"))
    p.add_argument("--only", nargs="+", default=[], metavar="PATTERN",
                   help="run ids to run (fnmatch patterns, e.g. 'lacma_s*'); default all")
    p.add_argument("--budget-minutes", type=float, default=28.0,
                   help="stop cleanly within this wall-clock (default %(default)s: a 30-min job)")
    p.add_argument("--grace-seconds", type=float, default=GRACE_S,
                   help="how long before the budget's end the run in flight is asked to stop "
                        "(and then killed at the end; default %(default)s s: time for a "
                        "trainer's checkpoint)")
    p.add_argument("--dry-run", action="store_true", help="print the plan with each run's state")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.budget_minutes <= 0:
        print("error: --budget-minutes must be > 0", file=sys.stderr)
        return 2
    if not 0 <= args.grace_seconds < 60 * args.budget_minutes:
        print(f"error: --grace-seconds must be in [0, the budget), got {args.grace_seconds}",
              file=sys.stderr)
        return 2
    os.chdir(ROOT)  # the plan's paths and the CLIs are relative to the repository root
    if "jax" not in sys.modules:  # (in-process callers, the tests, have their jax already)
        planner_on_cpu()
    try:
        paths = Paths.of(args.scale)
        runs = select(build_plan(args.scale, paths), args.stage, args.only)
        if not runs:
            print(f"error: no run of stage {args.stage} matches {args.only}", file=sys.stderr)
            return 2
        if args.dry_run:
            for r in runs:
                st = r.status()
                print(f"{st:8s} {r.stage:9s} {r.run_id:40s} {r.command(st == 'resume')}")
            return 0
        from experiments.execute import execute

        out = execute(runs, paths, 60.0 * args.budget_minutes, grace_s=args.grace_seconds,
                      min_start_s=min(MIN_START_S, args.grace_seconds + 60.0))
    except ExperimentError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print("; ".join(f"{k}: {len(v)}" for k, v in out.items()))
    if out["blocked"]:
        print("blocked runs wait for an earlier stage: " + ", ".join(out["blocked"]))
    print(f"report: python -m experiments.report --scale {args.scale}")
    return 1 if out["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
