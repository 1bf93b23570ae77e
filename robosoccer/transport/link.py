"""`Link`: how the match loop reaches the robots' main controllers, and the local fast path.

The headless runner (`robosoccer.play.run_match`) drives every link the same way. In the
overlapped lockstep (`LinkConfig.latency` 1, ``robosoccer play --latency 1``), once per
decision k:

    request(senses)   phase *sense* done: hand each main controller its `Sense` k (zenoh: publish)
    apply             the physics of period k runs on the answers to sense k-1 (`Match.apply`)
    book              the runner records period k and publishes it (referee, viewers)
    collect()         phase *decide*: every robot's answer to sense k — a `Command`, a `Fault`
                      or None (nothing came)
    after_tick(evts)  (inside book) publish referee state and world (zenoh only)

So the controllers think while the physics steps, and a robot acts on the previous decision, as
the real robot does (its main controller's command arrives after the frame it was computed
from). With latency 0 (the default) the runner calls ``collect()`` before ``apply`` and books
the previous period while the controllers think; with real time the wall clock paces it.
`LocalLink` calls the strategies through `robosoccer.runner.Runner`: the registered baselines in
this process, every other strategy in its own worker process (`robosoccer.isolation`, shared
memory; ``request`` hands the senses out so the workers think while the previous decision is
booked);
`robosoccer.transport.zenoh_link.ZenohLink` goes over zenoh (its controllers use the same
runner). Both hand `Match.apply` the same kind of list, whose latch and watchdog are the same
for everyone, so for the same answers they write the same record. No zenoh in this module.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol

from robosoccer.command import Command
from robosoccer.fault import Fault
from robosoccer.game import Event
from robosoccer.isolation import DecisionStats, team_logs
from robosoccer.isolation.report import strategy_counters
from robosoccer.link_faults.faulty_link import FaultyLink
from robosoccer.match import Match
from robosoccer.runner import Runner
from robosoccer.sense import Sense
from robosoccer.transport.config import LinkConfig
from robosoccer.transport.counters import link_counters
from robosoccer.transport.pacer import Pacer


class Link(Protocol):
    """What `run_match` needs from a transport."""

    def start(self) -> None:
        """Make the strategies and reset them; for zenoh, wait until every controller joined."""

    def request(self, senses: Sequence[Sense | None]) -> None:
        """Hand the senses of decision `Match.decisions` to the main controllers (None: that
        robot's sense was lost on the way, `robosoccer.link_faults`; it is not asked and answers None)."""

    def collect(self) -> Sequence[Command | Fault | None]:
        """Each robot's answer for that decision (None: nothing came), for `Match.apply`."""

    def after_tick(self, events: Sequence[Event]) -> None:
        """The decision has been simulated; ``events`` are its new events."""

    def counters(self) -> dict[str, Any]:
        """The link's counters for the JSON summary."""

    def strategy_counters(self) -> dict[str, Any]:
        """Per team: how its strategy ran and fared (`robosoccer.isolation.report`)."""

    def close(self) -> None:
        """Release everything (processes, sessions); safe to call twice and after errors."""


class LocalLink:
    """The in-process fast path: strategies called directly by the runner."""

    def __init__(self, config: LinkConfig, match: Match, specs: dict[str, str]) -> None:
        self.config = config
        self.match = match
        self.specs = specs
        self.runner: Runner | None = None
        self.logs: dict[str, Path | None] = {}
        self.pacer = Pacer(1.0 / match.config.rates.decision_hz) if config.realtime else None
        self._senses: Sequence[Sense | None] = ()

    def start(self) -> None:
        match = self.match
        robots = match.robots
        self.logs = team_logs(self.config.isolation, f"{match.config.name}-seed{match.seed}", self.specs)
        runner = self.runner = Runner.of(
            [self.specs[r.team.value] for r in robots],
            self.config.isolation,
            labels=[f"{r.team.value}/{r.number}" for r in robots],
            logs=[self.logs[r.team.value] for r in robots],
            teams=[r.team.value for r in robots],
        )
        runner.reset([match.info(r) for r in robots], [match.strategy_rng(i) for i in range(len(robots))])
        if self.pacer is not None:
            self.pacer.restart()

    def request(self, senses: Sequence[Sense | None]) -> None:
        assert self.runner is not None, "start() first"
        if self.pacer is not None:
            self._senses = senses
            return
        self.runner.request(senses)

    def collect(self) -> Sequence[Command | Fault | None]:
        assert self.runner is not None, "start() first"
        if self.pacer is not None:
            self.pacer.wait_for(self.match.decisions)
            return self.runner.decide(self._senses)
        return self.runner.collect()

    def after_tick(self, events: Sequence[Event]) -> None:
        del events

    def counters(self) -> dict[str, Any]:
        counters = link_counters("local", self.config, self.match)
        if self.pacer is not None:
            counters["overruns"] = self.pacer.overruns
        return counters

    def strategy_counters(self) -> dict[str, Any]:
        stats: dict[str, list[DecisionStats]] = {}
        if self.runner is not None:
            for robot, one in zip(self.match.robots, self.runner.stats, strict=True):
                stats.setdefault(robot.team.value, []).append(one)
        return strategy_counters(self.match, self.specs, self.config.isolation, stats, self.logs)

    def close(self) -> None:
        if self.runner is not None:
            self.runner.close()


def make_link(config: LinkConfig, match: Match, specs: dict[str, str]) -> Link:
    """The link ``config`` asks for (zenoh is imported only when used), behind the match's link
    faults if it has any (`robosoccer.link_faults.FaultyLink`: the same faults for every transport)."""
    link: Link
    if config.transport == "local":
        link = LocalLink(config, match, specs)
    else:
        from robosoccer.transport.zenoh_link import ZenohLink  # noqa: PLC0415 - the local path never imports zenoh

        link = ZenohLink(config, match, specs)
    if match.config.link.enabled:  # link faults (issue 14): one stage above every transport
        return FaultyLink(link, match)
    return link
