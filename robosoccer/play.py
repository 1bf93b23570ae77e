"""Headless matches: run a `Match` with strategies, write its record, summarise it.

`run_match` is the library entry point (`robosoccer play` and the tests use it); the CLI adds a
progress bar on stderr and the summary on stdout.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import strategies
from robosoccer.command import STOP, Command
from robosoccer.fault import Fault
from robosoccer.game import Event
from robosoccer.isolation.probe import probe
from robosoccer.link_faults.faulty_link import FaultyLink
from robosoccer.link_faults.stage import ENTRY_KIND
from robosoccer.match import Match, command_fields
from robosoccer.match_config import MatchConfig
from robosoccer.msl.server import RefboxConfig
from robosoccer.msl.session import RefboxSession
from robosoccer.record import (
    MAX_SEED,
    RecordWriter,
    check_record_path,
    check_target,
    claim_record,
    file_sha256,
    open_record,
)
from robosoccer.stats.feed import MatchFeed
from robosoccer.stats.record import STATS_KIND
from robosoccer.transport.config import LinkConfig, LinkError
from robosoccer.transport.link import make_link

RECORDS_DIR = Path("records")
"""Default folder for match records (git-ignored)."""

def check_seed(seed: int) -> int:
    """``seed`` if it is an int in 0 … `MAX_SEED`, else `ValueError` saying the range."""
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
        raise ValueError(f"seed must be an integer from 0 to 2**64-1, got {seed!r}")
    return seed


def check_duration(duration: float | None) -> float | None:
    """``duration`` if None or finite and > 0 simulated seconds, else `ValueError`."""
    if duration is not None and not (isinstance(duration, int | float) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a finite number of seconds > 0, got {duration!r}")
    return duration


@dataclass(frozen=True, slots=True)
class MatchResult:
    """What a finished (or capped) match reports. Times in seconds."""

    match: str
    seed: int
    score: dict[str, int]
    sim_seconds: float
    wall_seconds: float
    events: tuple[Event, ...]
    record: str | None
    record_sha256: str | None
    counters: dict[str, Any]
    stats: dict[str, Any] | None = None
    """The match statistics (`robosoccer.stats`; the record's ``stats`` entry)."""
    outcome: dict[str, Any] = field(default_factory=dict)
    """A knock-out tie's ``shootout`` and ``winner`` (`GameState.outcome`); empty otherwise."""

    @property
    def realtime_factor(self) -> float:
        return self.sim_seconds / self.wall_seconds if self.wall_seconds > 0 else math.inf

    def to_json(self) -> dict[str, Any]:
        return {
            "match": self.match,
            "seed": self.seed,
            "score": self.score,
            **self.outcome,
            "sim_seconds": round(self.sim_seconds, 6),
            "wall_seconds": round(self.wall_seconds, 3),
            "realtime_factor": round(self.realtime_factor, 2),
            "events": [e.to_dict() for e in self.events],
            "record": self.record,
            "record_sha256": self.record_sha256,
            "counters": self.counters,
            "stats": self.stats,
        }


def world_state(match: Match) -> dict[str, Any]:
    """The record's periodic world state: the simulation's full state vector and the game state."""
    return {
        "decision": match.decisions,
        "t": match.time,
        "sim": [float(v) for v in match.sim.state_vector()],
        "score": list(match.state.score),
        "mode": match.state.mode.value,
        **match.state.outcome(),
    }


def summary(match: Match) -> dict[str, Any]:
    """The record's closing summary: score (and a shoot-out's result), simulated seconds, decisions."""
    return {
        "score": list(match.state.score),
        **match.state.outcome(),
        "sim_seconds": match.time,
        "decisions": match.decisions,
    }


def run_match(
    config: MatchConfig,
    seed: int,
    *,
    duration: float | None = None,
    cyan: str | None = None,
    magenta: str | None = None,
    record: Path | None = None,
    progress: Callable[[Match], None] | None = None,
    link: LinkConfig | None = None,
    on_record: Callable[[RecordWriter], None] | None = None,
    refbox: RefboxConfig | None = None,
) -> MatchResult:
    """Play a match to full time (or ``duration`` simulated seconds) and write its record.

    ``link`` says how the main controllers are reached (default: called in this process, the
    fast path; `LinkConfig` for zenoh, spawned processes, real time). The record does not depend
    on the link: with every controller answering in time it is byte-identical. In lockstep with
    `LinkConfig.latency` 1 each decision's commands act in the next decision period, so the
    exchange with the controllers overlaps the physics (see `robosoccer.transport.link`). Wall time (and
    so the real-time factor) counts the match itself, not the controllers' start-up.

    The record is written as ``<path>.partial`` and renamed onto ``path`` at full time
    (`robosoccer.record.destination`): ``record`` (replaced if it is a regular file), or by default
    the first free one of ``records/<match>-seed<N>.rsrec``, ``…-2.rsrec``, …. Every argument and
    the path are checked before any file is touched (`ValueError`, `RecordPathError`).
    ``on_record`` is called with the writer once its ``.partial`` exists, so a caller can say
    where the record so far is if the match is interrupted. A failed write (a full disk) raises
    `RecordWriteError` with the entries before it kept in the ``.partial``.

    ``refbox`` serves the match to MSL base stations over TCP (`robosoccer.msl.session`): their
    worldstates and the server's notes go into the record, never into the match.
    """
    check_seed(seed)
    check_duration(duration)
    stem = f"{config.name}-seed{seed}"
    if record is not None:
        check_record_path(record)
    else:
        check_target(RECORDS_DIR / f"{stem}.rsrec")  # the folder must be one (or be creatable)
    specs = {"cyan": cyan or config.cyan, "magenta": magenta or config.magenta}
    link_config = link or LinkConfig()
    limits = link_config.isolation
    for spec in specs.values():
        if limits.isolates(spec):  # a stranger's module body runs in a probe process, not here
            probe(spec, limits.memory_mib, limits.start)
        else:
            strategies.resolve(spec)
    if record is not None and link_config.isolation.log_dir == RECORDS_DIR:  # isolation: logs beside the record
        link_config = replace(link_config, isolation=replace(link_config.isolation, log_dir=Path(record).parent))
    match = Match(config, seed)
    limit = math.inf if duration is None else duration
    state_period = max(1, round(config.state_every * config.rates.decision_hz))
    session = _refbox_session(refbox)  # MSL RefBox (issue 17)
    controllers = make_link(link_config, match, specs)
    faults = controllers if isinstance(controllers, FaultyLink) else None  # link faults (issue 14)
    feed = MatchFeed(match)  # match statistics, a frame per decision (robosoccer.stats)
    try:
        controllers.start()
        started = time.perf_counter()
        opened = open_record(record) if record is not None else claim_record(RECORDS_DIR, stem)
        with opened as writer:
            if on_record is not None:
                on_record(writer)
            writer.header(
                seed, config.to_dict(), strategies=specs, duration=duration, latency=link_config.latency,
                spread=match.sim.spread.to_record(),
            )
            writer.state(world_state(match))
            if session is not None:
                session.begin(match.state, writer)
            logged = 0

            def book_faults() -> None:
                """Link faults (issue 14): one ``link`` entry per finished exchange a fault hit."""
                if faults is not None:
                    for entry in faults.take_entries():
                        writer.entry(ENTRY_KIND, **entry)

            def book() -> None:
                """Record the decision just simulated (runs while the controllers decide the next)."""
                nonlocal logged
                feed.after_decision()
                writer.tick(match.decisions, [list(command_fields(c)) for c in match.applied])
                new = match.events[logged:]
                for event in new:
                    writer.event(event.to_dict())
                logged = len(match.events)
                book_faults()
                if match.decisions % state_period == 0:
                    writer.state(world_state(match))
                controllers.after_tick(new)
                if session is not None:
                    session.after_decision(match.state, match.decisions, writer)
                if progress is not None:
                    progress(match)

            if link_config.realtime or link_config.latency == 0:
                pending = False
                while not match.done and match.time < limit - 1e-9:
                    controllers.request(match.observe())
                    if pending:
                        book()
                    match.apply(controllers.collect())
                    pending = True
                if pending:
                    book()
            else:
                # Overlapped lockstep: decision k's physics runs on the commands decided from
                # sense k-1 while the controllers think about sense k (one decision of latency,
                # as on the real robot; the first period holds everyone in state 0).
                held: Sequence[Command | Fault | None] = [STOP] * len(match.robots)
                while not match.done and match.time < limit - 1e-9:
                    controllers.request(match.observe())
                    match.apply(held)
                    book()
                    held = controllers.collect()
            book_faults()
            writer.state(world_state(match))
            if session is not None:
                session.flush()
            stats = feed.result()
            writer.entry(STATS_KIND, stats=stats)
            writer.finish(summary(match))
        wall = time.perf_counter() - started
        counters = _counters(match)
        counters["link"] = controllers.counters()
        if session is not None:
            counters["refbox"] = session.counters()
        counters["strategies"] = controllers.strategy_counters()  # isolation: per team
    finally:
        controllers.close()
        if session is not None:
            session.close()
    score = {"cyan": match.state.score[0], "magenta": match.state.score[1]}
    return MatchResult(
        match=config.name,
        seed=seed,
        score=score,
        sim_seconds=match.time,
        wall_seconds=wall,
        events=tuple(match.events),
        record=str(writer.path),
        record_sha256=file_sha256(writer.path),
        counters=counters,
        stats=stats,
        outcome=match.state.outcome(),
    )


def _refbox_session(refbox: RefboxConfig | None) -> RefboxSession | None:
    """The MSL RefBox server of ``play --refbox``, listening; `LinkError` if it cannot bind."""
    if refbox is None:
        return None
    try:
        return RefboxSession(refbox)
    except OSError as exc:
        raise LinkError(f"--refbox {refbox.host}:{refbox.port}: cannot listen ({exc.strerror or exc})") from None


def _counters(match: Match) -> dict[str, Any]:
    c = match.counters
    return {
        "strategy_errors": c.strategy_errors,
        "invalid_commands": c.invalid_commands,
        "timeouts": c.timeouts,
        "held_by_referee": c.held_by_referee,
        "per_robot_errors": dict(sorted(c.per_robot_errors.items())),
    }
