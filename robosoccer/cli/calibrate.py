"""``robosoccer calibrate``: re-run every experiment of the paper in simulation, paper vs simulation.

Prints one table row per experiment as it finishes (or one JSON object with ``--json``); exit
status 0 when every experiment is within its tolerance, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from robosoccer.cli import types
from robosoccer.cli.arguments import Subparsers, add_json, load_robot


def add_parser(sub: Subparsers) -> None:
    """Declare ``calibrate`` and its flags."""
    cal = sub.add_parser(
        "calibrate",
        help="re-run the paper's experiments and compare",
        description="Re-run every experiment of the paper in simulation: paper vs simulation.",
    )
    add_json(cal)
    cal.add_argument("--robot", metavar="FILE.toml", help="RobotSpec overrides (unknown keys are errors)")
    cal.add_argument("--seed", type=types.seed, default=0, help="seed of the noise (default 0)")
    cal.add_argument(
        "--ideal", action="store_true", help="build every robot exactly to the drawing (no manufacturing spread)"
    )
    cal.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run the experiments with the ``--robot`` overrides and ``--seed``; 0 if all pass."""
    from robosoccer.calibrate import calibrate

    spec = load_robot(args.robot)
    started = time.perf_counter()
    rows = []
    for row in calibrate(spec, seed=args.seed, ideal=args.ideal):
        rows.append(row)
        if not args.json:
            if len(rows) == 1:
                print(f"{'experiment':28} {'paper':>8} {'sim':>8} {'unit':8} {'tolerance':22} result")
            mark = "pass" if row.ok else "FAIL"
            print(f"{row.name:28} {row.paper:8.3f} {row.sim:8.3f} {row.unit:8} {row.tolerance:22} {mark}")
            if row.note:
                print(f"{'':28}   {row.note}")
            sys.stdout.flush()
    elapsed = time.perf_counter() - started
    passed = sum(r.ok for r in rows)
    if args.json:
        experiments = [
            {
                "name": r.name,
                "paper": r.paper,
                "sim": r.sim,
                "unit": r.unit,
                "ok": r.ok,
                "tolerance": r.tolerance,
                "note": r.note,
            }
            for r in rows
        ]
        json.dump(
            {"experiments": experiments, "seed": args.seed, "ideal": args.ideal, "wall_seconds": round(elapsed, 2)},
            sys.stdout,
        )
        sys.stdout.write("\n")
    else:
        print(f"\n{passed}/{len(rows)} experiments within tolerance ({elapsed:.1f} s)")
    return 0 if passed == len(rows) else 1
