"""`Link`: how the match loop reaches the robots' main controllers, and the local fast path.

The headless runner (`robosoccer.play.run_match`) drives every link the same way. In the
overlapped lockstep (`LinkConfig.latency` 1, ``robosoccer play --latency 1``), once per
decision k:

    request(senses)   phase *sense* done: hand each main controller its `Sense` k (zenoh: publish)
    advance           the physics of period k runs on the commands decided from sense k-1
    book              the runner records period k and publishes it (referee, viewers)
    collect()         phase *decide*: every robot's command for sense k through its motion input
                      (fresh, else the last one, else the watchdog's state 0) → `Match.decide`
    after_tick(evts)  (inside book) publish referee state and world (zenoh only)

So the controllers think while the physics steps, and a robot acts on the previous decision, as
the real robot does (its main controller's command arrives after the frame it was computed
from). With latency 0 (the default) the runner calls ``collect()`` before ``advance`` and books
the previous period while the controllers think; with real time the wall clock paces it.
`LocalLink` calls the strategies in this process; `robosoccer.transport.zenoh_link.ZenohLink`
goes over zenoh. Both run the same `MotionInput` per robot and `Match.decide`, so for the same
commands they apply the same commands and write the same record. No zenoh in this module.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any, Protocol

import strategies
from robosoccer.command import Command
from robosoccer.game import Event
from robosoccer.match import Match
from robosoccer.sense import Sense
from robosoccer.transport.config import LinkConfig
from robosoccer.transport.watchdog import MotionInput


class Link(Protocol):
    """What `run_match` needs from a transport."""

    def start(self) -> None:
        """Make the strategies and reset them; for zenoh, wait until every controller joined."""

    def request(self, senses: Sequence[Sense]) -> None:
        """Hand the senses of decision `Match.decisions` to the main controllers."""

    def collect(self) -> list[Command]:
        """The commands for that decision, after the motion inputs and `Match.decide`."""

    def after_tick(self, events: Sequence[Event]) -> None:
        """The decision has been simulated; ``events`` are its new events."""

    def counters(self) -> dict[str, Any]:
        """The link's counters for the JSON summary."""

    def close(self) -> None:
        """Release everything (processes, sessions); safe to call twice and after errors."""


class Pacer:
    """Real-time mode: hold decision k until wall time ``start + k·period``."""

    def __init__(self, period: float) -> None:
        self.period = period
        self.start = time.monotonic()
        self.overruns = 0
        """Decisions that began more than a period late (the simulator could not keep up)."""

    def restart(self) -> None:
        self.start = time.monotonic()

    def wait_for(self, decision: int) -> None:
        """Return at the wall time of ``decision`` (at once, counted, if already late by > 1 period)."""
        target = self.start + decision * self.period
        now = time.monotonic()
        if target > now:
            time.sleep(target - now)
        elif now - target > self.period:
            self.overruns += 1
            self.start = now - decision * self.period


def select_commands(match: Match, inputs: Sequence[MotionInput], fresh: Sequence[Command | None]) -> list[Command]:
    """Each robot's applied command at this decision from its fresh one (or None)."""
    t = match.time
    return [inputs[i].select(t, command) for i, command in enumerate(fresh)]


def link_counters(transport: str, config: LinkConfig, match: Match, inputs: Sequence[MotionInput]) -> dict[str, Any]:
    """The counters every link reports (zenoh adds its own)."""
    return {
        "transport": transport,
        "clock": "realtime" if config.realtime else "lockstep",
        "watchdog_trips": sum(m.trips for m in inputs),
        "commands_kept": sum(m.kept for m in inputs),
    }


class LocalLink:
    """The in-process fast path: strategies called directly, same motion inputs."""

    def __init__(self, config: LinkConfig, match: Match, specs: dict[str, str]) -> None:
        self.config = config
        self.match = match
        self.specs = specs
        self.inputs = [MotionInput(config.watchdog) for _ in match.robots]
        self.controllers: list[Callable[[Sense], Command]] = []
        self.pacer = Pacer(1.0 / match.config.rates.decision_hz) if config.realtime else None
        self._senses: Sequence[Sense] = ()

    def start(self) -> None:
        match = self.match
        for i, robot in enumerate(match.robots):
            controller = strategies.make(self.specs[robot.team.value])
            controller.reset(match.info(robot), match.strategy_rng(i))
            self.controllers.append(controller.decide)
        if self.pacer is not None:
            self.pacer.restart()

    def request(self, senses: Sequence[Sense]) -> None:
        self._senses = senses

    def collect(self) -> list[Command]:
        if self.pacer is not None:
            self.pacer.wait_for(self.match.decisions)
        commands = self.match.decide(self.controllers, self._senses)
        return select_commands(self.match, self.inputs, commands)

    def after_tick(self, events: Sequence[Event]) -> None:
        del events

    def counters(self) -> dict[str, Any]:
        counters = link_counters("local", self.config, self.match, self.inputs)
        if self.pacer is not None:
            counters["overruns"] = self.pacer.overruns
        return counters

    def close(self) -> None:
        self.controllers = []


def make_link(config: LinkConfig, match: Match, specs: dict[str, str]) -> Link:
    """The link ``config`` asks for (zenoh is imported only when used)."""
    if config.transport == "local":
        return LocalLink(config, match, specs)
    from robosoccer.transport.zenoh_link import ZenohLink  # noqa: PLC0415 - the local path never imports zenoh

    return ZenohLink(config, match, specs)
