"""``robosoccer evaluate``: a trained policy (or random actions) over seeded episodes of a scenario.

Prints the score rate, the mean return and the mean episode length (``--json``: one object).
A policy needs the ``[rl]`` extra (``pip install -e ".[rl]"``); ``random`` does not.
"""

from __future__ import annotations

import argparse
import json
import sys

from robosoccer.cli import types
from robosoccer.cli.arguments import Subparsers, add_json, config_errors
from robosoccer.config import ConfigError


def add_parser(sub: Subparsers) -> None:
    """Declare ``evaluate`` and its flags."""
    evaluate = sub.add_parser(
        "evaluate",
        help="measure a trained policy (or random actions) on a scenario",
        description="Play seeded episodes of a scenario with a policy.zip (robosoccer train) or random "
        "actions and print the score rate, mean return and mean episode length.",
    )
    evaluate.add_argument("policy", metavar="POLICY", help="a policy.zip written by robosoccer train, or random")
    evaluate.add_argument("--scenario", required=True, metavar="SCENARIO", help="e.g. academy/empty_goal")
    evaluate.add_argument("--episodes", type=types.count, default=30, metavar="N",
                          help="episodes to play (default 30)")
    evaluate.add_argument("--seed", type=types.seed, default=0, help="episode i is seeded seed + i (default 0)")
    evaluate.add_argument("--deterministic", action="store_true",
                          help="play the mean of the policy's Gaussian instead of sampling it (as trained)")
    add_json(evaluate, "print the result as one JSON object on stdout")
    evaluate.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Evaluate and print the result."""
    from robosoccer.learn.extra import rl_message

    if args.policy != "random":
        message = rl_message("robosoccer evaluate POLICY")
        if message is not None:
            raise ConfigError(message)
    from robosoccer.learn.evaluate import evaluate

    with config_errors():
        result = evaluate(args.policy, args.scenario, episodes=args.episodes, seed=args.seed,
                          deterministic=args.deterministic)
    if args.json:
        json.dump(result.to_json(), sys.stdout)
        sys.stdout.write("\n")
    else:
        ends = ", ".join(f"{end} {count}" for end, count in result.ends.items())
        mode = " (deterministic)" if result.deterministic else ""
        print(f"{result.policy}{mode} on {result.scenario}, {result.episodes} episodes from seed {result.seed}: "
              f"score rate {result.score_rate:.2f}, mean return {result.mean_return:.3f}, mean length "
              f"{result.mean_length:.1f} steps ({result.mean_seconds:.1f} s); ends: {ends}")
    return 0
