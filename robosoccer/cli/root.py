"""The parser root and `main`: every subcommand module adds itself, in the order ``--help`` lists them.

`main` returns the process exit code: the subcommand's own, 2 for bad input (a `ConfigError`,
`StrategyError`, `RecordError` or `LinkError`, printed as one ``robosoccer: error:`` line on
stderr; argparse's own usage errors also exit 2) and 130 on Ctrl-C.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from robosoccer.cli import (
    bench,
    calibrate,
    evaluate,
    export,
    play,
    replay,
    router,
    strategy,
    tournament,
    train,
    watch,
)
from robosoccer.cli.types import OneLineParser
from robosoccer.config import ConfigError
from robosoccer.record import RecordError
from robosoccer.transport.config import LinkError
from strategies import StrategyError

SUBCOMMANDS = (calibrate, bench, play, strategy, router, watch, replay, export, tournament, train, evaluate)
"""The subcommand modules, in ``--help`` order; each has ``add_parser(sub)`` and ``run(args) -> int``."""


def build_parser() -> argparse.ArgumentParser:
    """The ``robosoccer`` parser; each parsed namespace carries its subcommand's ``run``."""
    parser = OneLineParser(
        prog="robosoccer",
        description="Multi-agent robot-soccer simulator of three-omni-wheel robots.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for module in SUBCOMMANDS:
        module.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Parse ``argv`` (default: the process arguments), run the subcommand, return its exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except (ConfigError, StrategyError, RecordError, LinkError) as exc:
        print(f"robosoccer: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
