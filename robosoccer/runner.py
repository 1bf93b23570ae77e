"""The runner: the one place where strategies are called.

A strategy (`strategies.base.Strategy`) is reset once per match with its `MatchInfo` and its
seeded generator, then asked once per decision: ``decide(sense) -> Command``. The runner turns
what comes back into what `robosoccer.match.Match.apply` takes: the `Command`, or a
`robosoccer.fault.Fault` when the strategy raised (``strategy_error``, ``"ValueError: boom"``;
``memory`` for a `MemoryError`), returned something else (``invalid_command``, ``"returned
str"``) or a `Command` changed past its checks (``invalid_command``, ``"invalid Command: ..."``).

Where each strategy runs is the runner's choice, per robot (`robosoccer.isolation`): the
registered baselines in this process; every other strategy in a worker process of its own, with
a time budget per decision and a memory limit, unless `Limits.trust` (``--trust``) — then in
process too. `Runner.request` hands out the senses (workers start thinking at once), and
`Runner.collect` waits for the workers together, each until its own deadline; a worker's
overrun, crash or memory fault is its robot's `Fault`, never the match's end. In process, a
failure in ``decide`` never escapes (`SystemExit` included; a `KeyboardInterrupt` is the
user's Ctrl-C and does); one in ``reset`` does (the match cannot start with it).

Every caller uses this module: `robosoccer.transport.link.LocalLink` (in process), the PettingZoo
env for the robots that are not learning agents, `robosoccer.bench`, and the main controller
over zenoh (`robosoccer.transport.controller`, in the simulator process, spawned, or remote),
which sends the fault over the wire. So a strategy's failure is judged one way for every
transport.
"""

from __future__ import annotations

import select
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

import strategies
from robosoccer.command import Command, is_valid, problem
from robosoccer.fault import Fault
from robosoccer.isolation.limits import DEFAULT_BUDGET_S, Limits
from robosoccer.isolation.player import DecisionStats, Worker, WorkerPlayer
from robosoccer.sense import MatchInfo, Sense


def decide(strategy: strategies.Strategy, sense: Sense) -> Command | Fault:
    """One decision of ``strategy`` on ``sense``: its `Command`, else the `Fault` it made."""
    try:
        command: object = strategy.decide(sense)  # a user's class: may break its contract
    except (Exception, SystemExit) as exc:  # a strategy's failure must never stop the match
        return Fault.raised(exc)
    if isinstance(command, Command):
        return command if is_valid(command) else Fault.forged(problem(command) or "")
    return Fault.returned(command)


class InProcessPlayer:
    """A strategy called in this process (a registered baseline, or any strategy with ``--trust``)."""

    fd = -1
    pending = False
    log: Path | None = None

    def __init__(self, strategy: strategies.Strategy, budget: float = DEFAULT_BUDGET_S) -> None:
        self.strategy = strategy
        self.budget = budget
        """Decisions longer than this (wall s) are counted as overruns, and still applied."""
        self.stats = DecisionStats()
        self.failed: Fault | None = None
        self._sense: Sense | None = None

    def start_reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        self.strategy.reset(info, rng)

    def send(self, sense: Sense) -> None:
        self._sense = sense

    def take(self) -> Command | Fault:
        assert self._sense is not None, "send() first"
        clock = time.perf_counter
        started = clock()
        answer = decide(self.strategy, self._sense)
        seconds = clock() - started
        stats = self.stats  # DecisionStats.note, inlined: this runs for every robot and decision
        stats.decisions += 1
        stats.timed += 1
        stats.total += seconds
        stats.longest = max(stats.longest, seconds)
        if seconds > self.budget:
            stats.overruns += 1
        return answer

    def close(self) -> None:
        """Nothing to release."""


def make_player(
    spec: str, limits: Limits, label: str = "robot", log: Path | None = None
) -> InProcessPlayer | WorkerPlayer:
    """One robot's player for ``spec``: a `WorkerPlayer` (its own process, started now) if
    ``limits`` isolates the spec (`Limits.isolates`), else the strategy in process. ``label``
    (e.g. ``"cyan/2"``) heads its output in ``log``, the file it is appended to (None: stderr)."""
    if limits.isolates(spec):
        return WorkerPlayer(spec, limits, label, log)
    return InProcessPlayer(strategies.make(spec), limits.budget)


class Runner:
    """The strategies of a match's robots (in the caller's robot order), each in this process
    or in its worker (`make_player`)."""

    def __init__(self, players: Sequence[Any]) -> None:
        self._players: list[InProcessPlayer | WorkerPlayer] = []
        self._workers: dict[int, Worker] = {}
        """The live workers by reply pipe (a team's worker once, however many robots it holds)."""
        self._poll = select.poll()
        for player in players:
            if isinstance(player, InProcessPlayer | WorkerPlayer):
                self._players.append(player)
            else:
                self._players.append(InProcessPlayer(player))
            if isinstance(self._players[-1], WorkerPlayer):
                worker = self._players[-1].worker
                if worker.fd not in self._workers:
                    self._workers[worker.fd] = worker
                    self._poll.register(worker.fd, select.POLLIN)
        self._all_workers = list(self._workers.values())
        self._asked = [True] * len(self._players)
        """Which players the last `request` handed a sense."""
        self.players = [p.strategy if isinstance(p, InProcessPlayer) else p for p in self._players]
        """Each robot's strategy object (called here) or its `WorkerPlayer`."""

    @classmethod
    def of(cls, specs: Sequence[str], limits: Limits | None = None, labels: Sequence[str] | None = None,
           logs: Sequence[Path | None] | None = None, teams: Sequence[str] | None = None) -> Runner:
        """A fresh player for each spec (`make_player`); without ``limits`` every strategy is
        called in process (the registered baselines always are). With `Limits.per_team`, the
        isolated robots of one of ``teams`` (each robot's team) share one `Worker`."""
        if limits is None:
            limits = Limits(trust=True)
        labels = labels or [f"robot {i}" for i in range(len(specs))]
        logs = logs or [None] * len(specs)
        teams = teams or labels
        groups: dict[tuple[str, str], list[int]] = {}
        if limits.per_team:
            for index, (spec, team) in enumerate(zip(specs, teams, strict=True)):
                if limits.isolates(spec):
                    groups.setdefault((team, spec), []).append(index)
        players: list[Any] = []
        workers: list[Worker] = []
        slots: dict[int, tuple[Worker, int]] = {}
        try:
            for (_, spec), members in groups.items():
                workers.append(Worker(spec, limits, [labels[i] for i in members], logs[members[0]]))
                slots.update({index: (workers[-1], slot) for slot, index in enumerate(members)})
            for index, (spec, label, log) in enumerate(zip(specs, labels, logs, strict=True)):
                if index in slots:
                    worker, slot = slots[index]
                    players.append(WorkerPlayer(spec, limits, label, log, worker=worker, slot=slot))
                else:
                    players.append(make_player(spec, limits, label, log))
        except BaseException:
            for player in players:
                player.close()
            for worker in workers:
                worker.close()
            raise
        return cls(players)

    @property
    def stats(self) -> list[DecisionStats]:
        """Each player's `DecisionStats`."""
        return [player.stats for player in self._players]

    @property
    def isolated(self) -> list[bool]:
        """Whether each player runs in a worker process."""
        return [player.fd >= 0 for player in self._players]

    def reset(self, infos: Sequence[MatchInfo], rngs: Sequence[np.random.Generator]) -> None:
        """Start a match: each strategy gets its robot's `MatchInfo` and generator (workers all
        at once, each within its start budget; a failure there is its robot's fault)."""
        for player, info, rng in zip(self._players, infos, rngs, strict=True):
            player.start_reset(info, rng)
        for worker in self._all_workers:
            worker.flush()
        self._wait()

    def request(self, senses: Sequence[Sense | None]) -> None:
        """Hand each strategy its robot's sense (workers start thinking now). A robot whose sense
        is None (lost on the link, `robosoccer.link_faults`) is not asked."""
        self._asked = [sense is not None for sense in senses]
        for player, sense in zip(self._players, senses, strict=True):
            if sense is not None:
                player.send(sense)
        for worker in self._all_workers:
            worker.flush()

    def collect(self) -> list[Command | Fault | None]:
        """Every strategy's answer to the senses of `request` (same order; None for a robot that
        was not asked)."""
        self._wait()
        return [player.take() if asked else None for player, asked in zip(self._players, self._asked, strict=True)]

    def decide(self, senses: Sequence[Sense | None]) -> list[Command | Fault | None]:
        """Every strategy's answer to its robot's sense (same order)."""
        self.request(senses)
        return self.collect()

    def _wait(self) -> None:
        """Until every worker with a request out has answered or passed its deadline."""
        waiting = [w for w in self._workers.values() if w.pending]
        poll, workers = self._poll, self._workers
        while waiting:
            now = time.monotonic()
            for worker in waiting:
                if now >= worker.deadline:
                    worker.expire()
            waiting = [w for w in waiting if w.pending]
            if not waiting:
                break
            timeout_ms = max(0.0, min(w.deadline for w in waiting) - now) * 1e3
            for fd, _ in poll.poll(timeout_ms + 0.5):
                worker = workers[fd]
                worker.wake()
                if worker.failed is not None:  # dead: its pipe stays readable (EOF)
                    poll.unregister(fd)
                    del workers[fd]
            waiting = [w for w in waiting if w.pending]

    def close(self) -> None:
        """End every worker (and release the rest); safe to call twice."""
        for player in self._players:
            player.close()
        for fd in list(self._workers):
            self._poll.unregister(fd)
        self._workers.clear()
