"""``robosoccer export RECORD --msl OUT.zip``: a record as the MSL RefBox would have logged it.

The record is re-simulated (`robosoccer.resimulation`: its commands, no strategies needed) and
every ``1/hz`` s of match time (default 10 Hz, the stations' rate) each team's worldstate is
written (`robosoccer.msl.teamview`: its own frame); the RefBox commands the referee's decisions
call for (`robosoccer.msl.feed`, the same ones ``play --refbox`` sends) go into the event log.
The zip holds, as the RefBox writes it:

- ``<stamp>.A.msl`` (cyan) and ``<stamp>.B.msl`` (magenta): a JSON array of
  ``{"teamName", "timestamp" (Unix ms), "gametimeMs", "worldstate"}``; ``gametimeMs`` is the
  match time since kick-off, ms;
- ``<stamp>.msl``: the event log (`robosoccer.msl.eventlog`).

Wall time: the match is placed to start at ``start_ms`` (default: the record file's modification time
minus the simulated duration — when it was played, for a record written at full time), and
every timestamp is that plus the match time, so one record exports to the same bytes each time.
``<stamp>`` is that start, UTC, as ``YYYYMMDD_HHMMSS``.

A record of ``play --refbox`` holds what the stations sent (``msl_worldstate``): a team that
sent any gets those, as they were sent and stamped at the decision they came in, instead of the
simulated view. ``teamName`` is the team's strategy (its class name for a ``module:Class``
spec), at most 16 characters. Intentions: if a team's strategy has an ``intention`` attribute (a string, read
after each decision), the strategies are run on the re-simulated senses (the record's seed gives
them the same generators as in play) only to read it; without one, robots carry no intention and
the team's is "".
"""

from __future__ import annotations

import json
import tempfile
import time
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import strategies
from robosoccer.game import Team, attack_direction
from robosoccer.match import Match
from robosoccer.msl.entries import NOTE_KIND, WORLDSTATE_KIND
from robosoccer.msl.eventlog import format_line, phase_after
from robosoccer.msl.feed import CommandFeed
from robosoccer.msl.protocol import RefboxCommand
from robosoccer.msl.teamview import team_worldstate
from robosoccer.record import RecordError, read_record
from robosoccer.resimulation import commands_of, match_from_header
from robosoccer.runner import Runner

TEAM_FILES = {"cyan": "A", "magenta": "B"}
"""Team colour → the letter of its worldstate log (the RefBox's team A is cyan)."""


@dataclass(frozen=True, slots=True)
class ExportResult:
    """What `export_msl` wrote: the zip, its member names, entries per team, event lines."""

    path: Path
    members: tuple[str, ...]
    entries: dict[str, int]
    events: int


class _ArrayWriter:
    """Writes a JSON array one element at a time to a text file."""

    def __init__(self, file: IO[str]) -> None:
        self.file = file
        self.count = 0
        file.write("[\n")

    def add(self, value: Mapping[str, Any]) -> None:
        self.file.write((",\n" if self.count else "") + json.dumps(value, separators=(",", ":")))
        self.count += 1

    def close(self) -> None:
        self.file.write("\n]\n")


def _intention_runner(match: Match, specs: Mapping[str, str]) -> Runner | None:
    """The strategies, reset as in play, if any of them has an ``intention``; else None."""
    try:
        players = [strategies.make(specs[robot.team.value]) for robot in match.robots]
    except (strategies.StrategyError, KeyError, ImportError):
        return None
    if not any(hasattr(player, "intention") for player in players):
        return None
    runner = Runner(players)
    runner.reset([match.info(r) for r in match.robots], [match.strategy_rng(i) for i in range(len(match.robots))])
    return runner


def export_msl(
    record_path: str | Path, out: str | Path, *, hz: float = 10.0, start_ms: int | None = None
) -> ExportResult:
    """Write the MSL log of the record at ``record_path`` to the zip ``out`` (module docstring).

    Raises `RecordError` if the record has no header or is not complete.
    """
    record = read_record(record_path)
    if record.header is None or not record.is_complete:
        raise RecordError(f"{record_path}: cannot export an incomplete record ({record.message})")
    if not hz > 0:
        raise ValueError(f"hz must be > 0, got {hz}")
    header = record.header
    match = match_from_header(header)
    config = match.config
    decision_hz = config.rates.decision_hz
    every = max(1, round(decision_hz / hz))
    duration_ms = round(1000 * sum(1 for e in record.entries if e["k"] == "tick") / decision_hz)
    if start_ms is None:
        start_ms = int(Path(record_path).stat().st_mtime * 1000) - duration_ms
    stamp = time.strftime("%Y%m%d_%H%M%S", time.gmtime(start_ms / 1000))
    sent = {e["team"] for e in record.entries if e["k"] == WORLDSTATE_KIND}
    specs = dict(header.get("strategies") or {})
    runner = _intention_runner(match, specs)
    names = {team: (specs.get(team, team).rpartition(":")[2] or team)[:16] for team in TEAM_FILES}
    robots = [(r.team.value, r.number) for r in match.robots]
    feed = CommandFeed()
    lines: list[str] = []
    phase = "Pre-Game"
    stage_start = 0.0

    def log(commands: Sequence[RefboxCommand]) -> None:
        nonlocal phase, stage_start
        for command in commands:
            after = phase_after(command.command, phase)
            if after != phase:
                phase, stage_start = after, match.time
            stopped = not match.state.mode.is_live and phase in ("1st Half", "2nd Half")
            shown = f"{phase} - STOP" if stopped else phase
            lines.append(
                format_line(
                    command, start_ms + round(1000 * match.time), match.time - stage_start, match.state.clock, shown
                )
            )

    with tempfile.TemporaryDirectory() as folder:
        files = {
            team: open(Path(folder) / f"{letter}.json", "w", encoding="utf-8")  # noqa: SIM115 - closed below
            for team, letter in TEAM_FILES.items()
        }
        try:
            arrays = {team: _ArrayWriter(file) for team, file in files.items()}
            for entry in record.entries:
                if entry["k"] == NOTE_KIND and entry.get("note") == "connected":
                    peer = str(entry.get("detail", "")).rpartition(":")[0]
                    lines += [
                        f"New BaseStation @ {peer}",
                        f"Connection from {peer} accepted - {str(entry['team']).capitalize()}",
                    ]
                if entry["k"] == WORLDSTATE_KIND:
                    arrays[entry["team"]].add(_entry(names[entry["team"]], start_ms, match.time, entry["worldstate"]))
                if entry["k"] != "tick":
                    continue
                if match.decisions == 0:
                    log(feed.start(match.state))
                intentions: dict[tuple[str, int], str] = {}
                if runner is not None:
                    runner.decide(match.observe())
                    said = [getattr(player, "intention", None) for player in runner.players]
                    intentions = {robots[i]: text for i, text in enumerate(said) if isinstance(text, str)}
                match.apply(commands_of(entry))
                log(feed.after(match.state))
                if match.decisions % every:
                    continue
                for team in TEAM_FILES:
                    if team in sent:
                        continue
                    team_intentions = {k: v for k, v in intentions.items() if k[0] == team}
                    worldstate = team_worldstate(
                        team,
                        names[team],
                        robots=robots,
                        pose=match.sim.pose.tolist(),
                        velocity=match.sim.velocity.tolist(),
                        engaged=[bool(v) for v in match.sim.ir.tolist()],
                        ball=(*match.sim.ball_position[0].tolist(), *match.sim.ball_velocity[0].tolist()),
                        attacks_positive_x=attack_direction(Team(team), match.state.half) > 0,
                        robot_radius=config.robot.radius,
                        intentions=team_intentions,
                        team_intention=next(iter(team_intentions.values()), ""),
                        battery=match.sim.battery_level.tolist(),
                    )
                    arrays[team].add(_entry(names[team], start_ms, match.time, worldstate))
            for array in arrays.values():
                array.close()
        finally:
            for file in files.values():
                file.close()
        out = Path(out)
        members = (*tuple(f"{stamp}.{letter}.msl" for letter in TEAM_FILES.values()), f"{stamp}.msl")
        with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as archive:
            for letter, member in zip(TEAM_FILES.values(), members, strict=False):
                archive.write(Path(folder) / f"{letter}.json", member)
            archive.writestr(members[2], "".join(line + "\n" for line in lines))
    return ExportResult(out, members, {team: arrays[team].count for team in TEAM_FILES}, len(lines))


def _entry(name: str, start_ms: int, t: float, worldstate: Mapping[str, Any]) -> dict[str, Any]:
    return {
        "teamName": name,
        "timestamp": start_ms + round(1000 * t),
        "gametimeMs": round(1000 * t),
        "worldstate": worldstate,
    }
