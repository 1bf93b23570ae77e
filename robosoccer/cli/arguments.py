"""What the subcommands share: the flags several of them declare, and how bad values become errors.

A flag declared here reads the same in every subcommand that has it (`--connect`/`--listen`
endpoints, `--match ID`, `--wait S`, `--json`, `--quiet`); a value that the engine rejects with a
`ValueError` becomes a `ConfigError`, which `root.main` prints as one line with exit status 2.

The value checkers (`seed`, `seconds`, `match_time`, `output_file`, `record_file`, `existing_file`) are
argparse ``type=`` functions: they run while the command line is parsed, so a bad value stops
the command before any file is touched, and with `one_line_errors` it is reported as one line
``robosoccer play: error: argument --seed: …`` with exit status 2 (no usage block, no traceback).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, TypeAlias

from robosoccer.ball import BallSpec
from robosoccer.cli.types import existing_file, positive_seconds
from robosoccer.config import ConfigError, load_toml, override
from robosoccer.robot.spec import RobotSpec
from robosoccer.transport.config import DEFAULT_JOIN_TIMEOUT_S

if TYPE_CHECKING:
    from robosoccer.isolation import Limits

Subparsers: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"
"""What `ArgumentParser.add_subparsers` returns: each subcommand's `add_parser` adds itself to it."""

Arguments: TypeAlias = "argparse.ArgumentParser | argparse._ArgumentGroup"
"""A parser or one of its argument groups: where a shared flag is declared."""


def load_robot(path: str | Path | None) -> RobotSpec:
    """The default `RobotSpec` with the overrides of a TOML file (if given) applied."""
    spec = RobotSpec()
    if path is None:
        return spec
    spec = override(spec, load_toml(path), source=path)
    if not spec.handler.mouth_width < 2 * BallSpec().radius:  # the experiments' ball must fit the mouth
        raise ConfigError(f"handler in {path}: mouth_width must be < the ball's diameter {2 * BallSpec().radius:g} m")
    return spec


@contextmanager
def config_errors() -> Iterator[None]:
    """Turn a `ValueError` raised inside (a bad flag value) into a `ConfigError` with its message."""
    try:
        yield
    except ValueError as exc:
        raise ConfigError(str(exc)) from None


def add_endpoints(parser: Arguments, flag: str, help_text: str, *, required: bool = False) -> None:
    """A repeatable zenoh endpoint flag (``--connect``/``--listen``); its values are a list, empty if not given."""
    if required:
        parser.add_argument(flag, action="append", required=True, metavar="ENDPOINT", help=help_text)
    else:
        parser.add_argument(flag, action="append", default=[], metavar="ENDPOINT", help=help_text)


def add_match_id(parser: Arguments) -> None:
    """``--match ID``: the zenoh key namespace of a running match, as ``robosoccer play --match-id`` set it."""
    parser.add_argument("--match", required=True, metavar="ID", help="the match id (robosoccer play --match-id)")


def add_wait(parser: Arguments, what: str) -> None:
    """``--wait S``: wall seconds to wait for the other end of the link (``what`` completes the help text)."""
    parser.add_argument(
        "--wait",
        type=positive_seconds,
        default=DEFAULT_JOIN_TIMEOUT_S,
        metavar="S",
        help=f"how long to wait for {what} (default {DEFAULT_JOIN_TIMEOUT_S:g})",
    )


def add_secure(parser: Arguments) -> None:
    """``--secure DIR`` (secure link, issue 14): credentials, access control and mutual TLS."""
    parser.add_argument(
        "--secure", metavar="DIR",
        help="close the link to strangers: team credentials, access control (deny by default) and, on tls/ "
        "endpoints, mutual TLS; DIR holds the secrets and each role's zenoh client file (created 0600 "
        "when missing, reused when present)",
    )


def add_client_config(parser: Arguments, role: str) -> None:
    """``--config FILE``: a zenoh client configuration, e.g. a secure match's ``DIR/<role>.json5``."""
    parser.add_argument("--config", metavar="FILE", type=existing_file,
                        help=f"zenoh client configuration to connect with, e.g. DIR/{role}.json5 of play --secure DIR")


def secure_folder(path: str | None, listen: tuple[str, ...]) -> str | None:
    """``--secure``'s folder, prepared now (bad folder: `ConfigError`); warns on stderr when
    ``listen`` reaches beyond this host without it."""
    from robosoccer.transport.config import open_listen_warning

    warning = open_listen_warning(listen, path)
    if warning is not None:
        print(warning, file=sys.stderr)
    if path is None:
        return None
    from robosoccer.security import SecureDirError, prepare_secure_dir

    try:
        return str(prepare_secure_dir(path).path)
    except (OSError, SecureDirError) as exc:
        raise ConfigError(f"--secure {path}: {exc}") from None


def add_json(parser: Arguments, help_text: str = "print one JSON object on stdout") -> None:
    """``--json``: machine-readable output on stdout instead of the text report."""
    parser.add_argument("--json", action="store_true", help=help_text)


def add_quiet(parser: Arguments) -> None:
    """``--quiet``: no progress bar on stderr."""
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def say(command: str, message: str) -> None:
    """One line ``robosoccer COMMAND: MESSAGE`` on stderr."""
    print(f"robosoccer {command}: {message}", file=sys.stderr)


def add_isolation(parser: Arguments, teams: bool = False) -> None:
    """``--trust``, ``--budget S``, ``--start-budget S``, ``--memory MIB`` (and with ``teams``,
    ``--worker-per robot|team``): where the strategies that are not registered baselines run, and
    their limits (docs/isolation.md)."""
    from robosoccer.isolation.limits import DEFAULT_BUDGET_S, DEFAULT_MEMORY_MIB, DEFAULT_START_S

    parser.add_argument(
        "--trust",
        action="store_true",
        help="run every strategy in this process (faster; gives up the time budget, the memory limit, the "
        "log file, and survival of a strategy's crash or os._exit)",
    )
    parser.add_argument(
        "--budget", type=positive_seconds, default=DEFAULT_BUDGET_S, metavar="S",
        help=f"wall seconds a strategy worker has for one decision (default {DEFAULT_BUDGET_S:g})",
    )
    parser.add_argument(
        "--start-budget", type=positive_seconds, default=DEFAULT_START_S, metavar="S",
        help=f"wall seconds a strategy worker has to start, __init__ and reset (default {DEFAULT_START_S:g})",
    )
    parser.add_argument(
        "--memory", type=memory_mib, default=DEFAULT_MEMORY_MIB, metavar="MIB",
        help=f"address-space limit of each strategy worker, MiB, 64 to 1048576 (default {DEFAULT_MEMORY_MIB})",
    )
    if teams:
        parser.add_argument(
            "--worker-per", choices=("robot", "team"), default="robot",
            help="with --transport local: a worker process per robot (default: a hang, crash or memory "
            "fault costs only that robot) or per team (faster: one round trip per team and decision, but "
            "such a fault costs the whole team, and the budget is for the team's whole answer)",
        )


def memory_mib(text: str) -> int:
    """An argparse type: an integer number of MiB from 64 to 1048576."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer number of MiB from 64 to 1048576, got {text!r}") from None
    if not 64 <= value <= 1 << 20:
        raise argparse.ArgumentTypeError(f"must be an integer number of MiB from 64 to 1048576, got {text!r}")
    return value


def isolation_limits(args: argparse.Namespace) -> Limits:
    """The `Limits` of `add_isolation`'s flags."""
    from robosoccer.isolation import Limits

    return Limits(
        budget=args.budget, start=args.start_budget, memory_mib=args.memory, trust=args.trust,
        per_team=getattr(args, "worker_per", "robot") == "team",
    )
