"""Argparse ``type=`` functions for the subcommands' numbers, and the parser that errs in one line.

Each function turns the flag's text into its value or raises `argparse.ArgumentTypeError` with
the allowed range, so a bad value (``nan``, ``inf``, ``-5``, ``0``, ``2**76``) ends the command
before anything runs, as one line on stderr with exit status 2:

    robosoccer play: error: argument --duration: must be a number in (0, 86400] s, got 'nan' (...)

The file types (`output_file`, `record_file`, `existing_file`) refuse what must never be read
or replaced: a directory, a device, a FIFO, another run's ``.partial``.

The ranges are `robosoccer.config.Range` values, like the spec fields' ones: durations up to a
day (`DAY_S`), seeds 0..2**64 − 1 (`robosoccer.record.MAX_SEED`, the largest integer a record header
holds; numpy's `SeedSequence` takes any non-negative integer), robot
numbers 0..10 (eleven a side). Importing this module loads no engine.
"""

from __future__ import annotations

import argparse
import os
import stat
from typing import NoReturn

from robosoccer.config import DAY_S, Range

SEED_RANGE = Range(0, (1 << 64) - 1)
"""Seeds of ``play --seed`` and ``calibrate --seed``."""
MAX_ROBOT_NUMBER = 10
"""Highest robot number: `robosoccer.match_config.MAX_PLAYERS` (11) a side, numbered from 0."""


class OneLineParser(argparse.ArgumentParser):
    """An `argparse.ArgumentParser` whose usage errors are one line (``PROG: error: MESSAGE``)
    naming where the full usage is, instead of the usage block and the message (exit 2 as before)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _number(text: str, allowed: Range) -> float:
    """``text`` as a float in ``allowed``, or `argparse.ArgumentTypeError` naming the range."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if value not in allowed:
        raise argparse.ArgumentTypeError(f"must be a number {allowed}, got {text[:40]!r}")
    return value


def _integer(text: str, allowed: Range) -> int:
    """``text`` as an int in ``allowed``, or `argparse.ArgumentTypeError` naming the range."""
    try:
        value = int(text)
    except ValueError:
        value = None
    if value is None or value not in allowed:
        raise argparse.ArgumentTypeError(f"must be an integer {allowed}, got {text[:40]!r}")
    return value


def positive_seconds(text: str) -> float:
    """A duration in (0, 86400] s: ``--duration``, ``--deadline``, ``--watchdog``, ``--wait``,
    ``--seconds``, ``--idle``."""
    return _number(text, Range(0.0, DAY_S, "s", open_low=True))


def match_time(text: str) -> float:
    """A time on the match clock in [0, 86400] s: ``replay --at``."""
    return _number(text, Range(0.0, DAY_S, "s"))


def frame_rate(text: str) -> float:
    """Frames per second of match time in (0, 1000]: ``replay --fps`` (the physics runs at 300 Hz;
    more frames than that show nothing new)."""
    return _number(text, Range(0.0, 1000.0, "frames/s", open_low=True))


def seed(text: str) -> int:
    """A match or noise seed in 0..2**64 − 1 (`SEED_RANGE`): ``--seed``."""
    return _integer(text, SEED_RANGE)


def minutes(text: str) -> float:
    """Wall-clock minutes in (0, 1440]: ``train --minutes``."""
    return _number(text, Range(0.0, DAY_S / 60.0, "min", open_low=True))


def count(text: str) -> int:
    """A count in 1..10**12: ``train --steps``, ``evaluate --episodes``."""
    return _integer(text, Range(1, 10**12))


def robot_number(text: str) -> int:
    """A robot number in 0..10 (`MAX_ROBOT_NUMBER`; 0 keeps goal): ``strategy --robot``."""
    return _integer(text, Range(0, MAX_ROBOT_NUMBER))


def output_file(text: str) -> str:
    """A file to write: a regular file (replaced) or a new name in a folder that is or can be made.

    A directory, device, FIFO or socket is refused, so an output never replaces one.
    """
    from robosoccer.record.destination import check_target
    from robosoccer.record.frame import RecordPathError

    try:
        check_target(text, "output")
    except RecordPathError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def record_file(text: str) -> str:
    """``play --record``: an `output_file` whose ``.partial`` does not exist yet (another run's,
    or one a crash left)."""
    from robosoccer.record.destination import check_record_path
    from robosoccer.record.frame import RecordPathError

    try:
        check_record_path(text)
    except RecordPathError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None
    return text


def existing_file(text: str) -> str:
    """A file to read: it must exist and be a regular file (not a directory, device or FIFO)."""
    try:
        mode = os.stat(text).st_mode
    except OSError as exc:
        raise argparse.ArgumentTypeError(f"{text}: {exc.strerror}") from None
    if stat.S_ISDIR(mode):
        raise argparse.ArgumentTypeError(f"{text} is a directory, not a file")
    if not stat.S_ISREG(mode):
        raise argparse.ArgumentTypeError(f"{text} is not a regular file")
    return text
