"""Strategies that fail in every way a strategy can, for the isolation tests (loaded by path).

Each drives forward for `GOOD` decisions, then commits its fault on every later decision (a
fault in ``__init__``/``reset`` comes first). Not a test module: pytest collects no test here.

The ``time.sleep(60)`` calls are the faults under test (a hang): they run inside a worker
process, which the engine gives up on after its budget and kills; no test waits for them.
"""

from __future__ import annotations

import ctypes
import os
import sys
import time
from typing import ClassVar

import numpy as np

from robosoccer.command import Command
from robosoccer.sense import MatchInfo, Sense

GOOD = 10
"""Decisions each strategy answers well before it fails (0.2 s at 50 Hz)."""


class Faulty:
    """Drives forward, then calls `fault` every decision."""

    def reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        del info, rng
        self.calls = 0

    def decide(self, sense: Sense) -> Command:
        self.calls += 1
        if self.calls <= GOOD:
            return Command(1, 0.0, 200.0)
        return self.fault()

    def fault(self) -> Command:
        """The fault this strategy commits; each subclass below is one kind."""
        raise TypeError(f"{type(self).__name__} names no fault: use one of the subclasses")


class Raise(Faulty):
    def fault(self) -> Command:
        raise ValueError("boom")


class Exit(Faulty):
    def fault(self) -> Command:
        sys.exit(3)


class Interrupt(Faulty):
    def fault(self) -> Command:
        raise KeyboardInterrupt


class Garbage(Faulty):
    def fault(self) -> Command:
        return "full speed ahead"  # type: ignore[return-value]


class ForgedNaN(Faulty):
    def fault(self) -> Command:
        command = Command(1, 0.0, 100.0)
        object.__setattr__(command, "heading_deg", float("nan"))
        return command


class Forged99(Faulty):
    def fault(self) -> Command:
        command = Command(1, 0.0, 100.0)
        object.__setattr__(command, "state", 99)
        return command


class Sleep(Faulty):
    def fault(self) -> Command:
        time.sleep(60)
        return Command()


class Spin(Faulty):
    def fault(self) -> Command:
        while True:
            pass


class HangInit(Faulty):
    def __init__(self) -> None:
        time.sleep(60)


class HangReset(Faulty):
    def reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        time.sleep(60)


class OsExit(Faulty):
    def fault(self) -> Command:
        os._exit(3)


class Segfault(Faulty):
    def fault(self) -> Command:
        ctypes.string_at(0)
        return Command()


class Memory(Faulty):
    def fault(self) -> Command:
        self.hoard = bytearray(64 << 30)
        return Command()


class Good(Faulty):
    def fault(self) -> Command:
        return Command(1, 0.0, 100.0)


class Printer(Faulty):
    """Never fails: prints on stdout and stderr every decision (and at the C level)."""

    def fault(self) -> Command:
        print("hello from the strategy")
        print("and on stderr", file=sys.stderr)
        os.write(1, b"raw fd 1\n")
        return Command(1, 0.0, 100.0)


class ByRobot:
    """Each robot of a team plays the class `ROSTER` names for its team and number."""

    ROSTER: ClassVar[dict[str, tuple[type, ...]]] = {
        "cyan": (Raise, Exit, Interrupt, Garbage, ForgedNaN, Forged99),
        "magenta": (HangReset, OsExit, Segfault, Memory, Printer, Good),
    }

    def reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        self.inner = self.ROSTER[info.team][info.number]()
        self.inner.reset(info, rng)

    def decide(self, sense: Sense) -> Command:
        return self.inner.decide(sense)


class ByRobotTimed(ByRobot):
    """The wall-clock kinds: magenta's robots sleep and spin."""

    ROSTER: ClassVar[dict[str, tuple[type, ...]]] = {"magenta": (Sleep, Spin)}


class ByRobotTeam(ByRobot):
    """For a worker per team: magenta's robot 0 is good, robot 1 ends the process (``os._exit``)."""

    ROSTER: ClassVar[dict[str, tuple[type, ...]]] = {"magenta": (Good, OsExit)}
