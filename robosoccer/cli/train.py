"""``robosoccer train``: PPO on an academy scenario; a progress bar on stderr, the result on stdout.

Needs the ``[rl]`` extra (``pip install -e ".[rl]"``); without it, one line naming the extra and
exit 2. The run's files (policy, model, checkpoints, CSV logs) are listed in
`robosoccer.learn.train`; ``--out`` defaults to ``runs/<scenario>-seed<S>``. Ctrl-C stops the
training, writes the policy so far and exits 130.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from robosoccer.cli import types
from robosoccer.cli.arguments import Subparsers, add_json, add_quiet, config_errors
from robosoccer.config import ConfigError

if TYPE_CHECKING:
    from tqdm import tqdm

    from robosoccer.learn.train import TrainProgress

RUNS_DIR = Path("runs")
"""Default folder for training runs (git-ignored)."""


def add_parser(sub: Subparsers) -> None:
    """Declare ``train`` and its flags."""
    train = sub.add_parser(
        "train",
        help="train a policy on an academy scenario (needs the [rl] extra)",
        description="Train a policy with PPO (Stable-Baselines3) on a scenario, e.g. academy/empty_goal; "
        "play it with --cyan policy:DIR/policy.zip. Needs pip install -e \".[rl]\".",
    )
    train.add_argument("scenario", metavar="SCENARIO",
                       help="a scenario match file or bundled name, e.g. academy/empty_goal")
    train.add_argument("--algo", choices=("ppo",), default="ppo", help="the algorithm (default ppo)")
    budget = train.add_mutually_exclusive_group()
    budget.add_argument("--minutes", type=types.minutes, metavar="M",
                        help="wall-clock minutes to train (default 8 unless --steps)")
    budget.add_argument("--steps", type=types.count, metavar="N", help="environment steps to train")
    train.add_argument("--out", metavar="DIR", help="where to write the run (default runs/<scenario>-seed<S>)")
    train.add_argument("--seed", type=types.seed, default=0, help="seed of the run, 0 to 2**64-1 (default 0)")
    add_json(train, "print the result as one JSON object on stdout")
    add_quiet(train)
    train.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Train, then print where the policy is and how the last episodes went."""
    from robosoccer.learn.extra import rl_message

    message = rl_message("robosoccer train")
    if message is not None:
        raise ConfigError(message)
    from robosoccer.learn.train import scenario_env, train
    from robosoccer.match_config import load_match

    with config_errors():
        config = load_match(args.scenario)  # a bad scenario fails before any file is written
        scenario_env(config)
    name = config.name
    minutes = args.minutes if args.minutes is not None or args.steps is not None else 8.0
    out = Path(args.out) if args.out else RUNS_DIR / f"{name}-seed{args.seed}"
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out {out}: not a directory")
    bar = _Bar(minutes, args.steps, disabled=args.quiet)

    try:
        with config_errors():
            result = train(args.scenario, algo=args.algo, minutes=minutes, steps=args.steps, out=out,
                           seed=args.seed, progress=bar.show)
    finally:
        bar.close()
    if args.json:
        json.dump(result.to_json(), sys.stdout)
        sys.stdout.write("\n")
    else:
        rate = "no episode ended" if result.score_rate is None else (
            f"score rate {result.score_rate:.2f}, mean return {result.mean_return:.3f} over the last "
            f"{min(result.episodes, 100)} episodes")
        print(f"{result.scenario}: {result.steps} steps in {result.seconds:.0f} s, {result.episodes} episodes, {rate}")
        print(f"policy: {result.policy}")
    if result.interrupted:
        print(f"robosoccer train: interrupted; the policy so far is {result.policy}", file=sys.stderr)
        return 130
    return 0


class _Bar:
    """The progress bar: wall seconds toward ``--minutes`` or steps toward ``--steps``, with
    the last episodes' mean return and score rate."""

    def __init__(self, minutes: float | None, steps: int | None, *, disabled: bool) -> None:
        self.by_time = steps is None
        self.total = 60.0 * minutes if self.by_time and minutes is not None else float(steps or 0)
        self.disabled = disabled
        self.bar: tqdm[None] | None = None

    def show(self, now: TrainProgress) -> None:
        """Draw ``now`` (the bar appears at the first rollout, so an early error comes alone)."""
        if self.disabled:
            return
        if self.bar is None:
            from tqdm import tqdm

            unit = "s" if self.by_time else "step"
            layout = "{l_bar}{bar}| {n:.0f}/{total:.0f} " + unit + " [{elapsed}<{remaining}{postfix}]"
            self.bar = tqdm(total=self.total, unit=unit, file=sys.stderr, leave=False, bar_format=layout)
        self.bar.n = min(self.bar.total, now.elapsed if self.by_time else now.steps)
        speed = now.steps / max(now.elapsed, 1e-9)
        fields = [f"{now.steps} steps", f"{speed:.0f} steps/s", f"{now.episodes} episodes"]
        if now.mean_return is not None and now.score_rate is not None:
            fields += [f"return {now.mean_return:.2f}", f"score rate {now.score_rate:.2f}"]
        self.bar.set_postfix_str(", ".join(fields), refresh=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
