"""`verify`: a record is verified only if it is whole and a re-simulation reproduces every entry.

The match is rebuilt from the header's config and seed and fed the recorded commands
(`robosoccer.resimulation`); each entry is then compared, in file order, with what the
re-simulation holds at that point:

- the file: complete — magic, header, every frame's length and CRC-32, the end entry with the
  right count, not a byte more. Any damage (a flipped bit, a cut, bytes appended) fails and the
  message gives the byte offset and what was read there (`robosoccer.record.reader`).
- ``tick``: its index is the next decision; it holds one valid command per robot, and they are
  the commands the match applies (so a command the referee would have held in a stoppage fails).
- ``state``: every field — decision, match time, the simulation's full state vector (bit for
  bit), score, play mode.
- ``event``: a referee event must be the next one the re-simulation's referee emits, every field
  equal (floats bit for bit), and no event the referee emits may be missing from the record.
  Events the commands do not carry (a controller's fault, a watchdog trip: kinds the referee
  never emits) cannot be re-derived; their time, robot and place are checked against the
  re-simulation at the start of that decision.
- ``stats``: the match statistics (`robosoccer.stats`) equal those computed from the
  re-simulation so far, every field (floats bit for bit). Records from before the statistics
  have no such entry and verify as before.
- ``end``: the summary (score, simulated seconds, decisions) equals the re-simulation's, and the
  match ended where the header says: at full time, or at its ``duration``.
- ``link`` (link faults, docs/protocol.md "Faults"): the faults the seed draws for that exchange,
  given which controllers fell silent, re-derived by `robosoccer.link_faults.check.FaultCheck`;
  no exchange may have faults the record does not state.
- ``msl_worldstate`` and ``refbox`` (``play --refbox``): what base stations sent, which the
  match never reads; their decision stamp, team and shape are checked
  (`robosoccer.msl.entries.check_entry`).
- an entry of any other kind fails: it cannot be verified.

Floats are compared by their bits, so -0.0 differs from 0.0. The first difference stops the
check; the message names the entry (its byte offset, the decision), the field, the recorded
value and the re-simulated one.
"""

from __future__ import annotations

import struct
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from robosoccer.game import EventKind
from robosoccer.link_faults.check import FaultCheck, FaultMismatchError
from robosoccer.link_faults.stage import ENTRY_KIND as LINK_KIND
from robosoccer.match import Match, command_fields
from robosoccer.msl.entries import ENTRY_KINDS as MSL_ENTRY_KINDS
from robosoccer.msl.entries import check_entry as check_msl_entry
from robosoccer.play import summary, world_state
from robosoccer.record import Record, plain, read_record
from robosoccer.resimulation import commands_of, match_from_header
from robosoccer.stats.feed import MatchFeed
from robosoccer.stats.record import STATS_KIND

REFEREE_KINDS = frozenset(str(kind) for kind in EventKind) - {EventKind.IMPOSTOR, EventKind.STRATEGY_FAULT}
"""Event kinds the referee emits, so a re-simulation reproduces them; other kinds are inputs
(``impostor`` is the link's; ``strategy_fault`` is the match's record of a controller's failure:
the commands carry its effect)."""

_TIME_TOLERANCE_S = 1e-9
"""How far short of its ``duration`` a capped match may stop, s (`run_match` stops at t ≥ duration − 1e-9)."""


@dataclass(frozen=True, slots=True)
class Verification:
    """Outcome of `verify`: ``ok`` only for a complete record whose every entry matches."""

    ok: bool
    states_checked: int
    first_mismatch: int | None
    """Decision index at the first entry that did not match the re-simulation, or None."""
    record_status: str
    message: str
    entries_checked: int = 0
    """Entries (ticks, states, events, statistics) that matched, end entry not counted."""
    damage_offset: int | None = None
    """Byte offset where the file's damage starts (the reader's), or None."""
    mismatch_offset: int | None = None
    """Byte offset of the frame of the first entry that did not match, or None."""


class _MismatchError(Exception):
    """An entry differs from the re-simulation; the message says how."""


def _check_spread(header: Mapping[str, Any], match: Match) -> None:
    """`ValueError` unless the header's manufacturing spread (if it has one; records from before
    issue 18 have none) is the one the re-simulation draws from the seed."""
    spread = header.get("spread")
    if spread is not None and spread != match.sim.spread.to_record():
        raise ValueError("its manufacturing spread ('spread') is not the one the seed draws")


def verify(path: str | Path) -> Verification:
    """Re-simulate the record at ``path`` and compare every entry it stores (see module).

    Raises `RecordError` only if ``path`` is not a record at all (unreadable, no magic).
    """
    record: Record = read_record(path)
    if record.header is None:
        return Verification(False, 0, None, record.status, record.message, damage_offset=record.damage_offset)
    try:
        match = match_from_header(record.header)
        _check_spread(record.header, match)
    except (ValueError, TypeError, KeyError) as exc:
        return Verification(
            False,
            0,
            0,
            record.status,
            f"{path}: the header at byte 8 does not rebuild a match: {exc}",
            mismatch_offset=8,
        )
    check = _Check(match)
    for offset, entry in zip(record.offsets, record.entries, strict=True):
        try:
            check.entry(entry)
        except (_MismatchError, ValueError, TypeError, KeyError, IndexError) as exc:
            return _failed(path, record, check, offset, entry.get("k"), exc=exc)
    if not record.is_complete:
        prefix = f"the {check.entries} entries before it match the re-simulation"
        return Verification(
            False,
            check.states,
            None,
            record.status,
            f"{record.message} ({prefix})",
            check.entries,
            record.damage_offset,
        )
    assert record.end is not None
    try:
        check.end(record.end, record.header)
    except (_MismatchError, ValueError, TypeError, KeyError, IndexError) as exc:
        return _failed(path, record, check, record.end_offset, "end", exc=exc)
    score = "–".join(str(goals) for goals in match.state.score)
    message = (
        f"{path}: {check.ticks} ticks, {check.states} states, {check.events} events, "
        f"{f'{check.faults.entries} link entries, ' if check.faults else ''}"
        f"{'the statistics' if check.stats else 'no statistics'} and the end summary "
        f"match the re-simulation (score {score} at {match.time:.2f} s)"
    )
    return Verification(True, check.states, None, record.status, message, check.entries)


def _failed(
    path: str | Path, record: Record, check: _Check, offset: int | None, kind: object, *, exc: Exception
) -> Verification:
    problem = str(exc) if isinstance(exc, _MismatchError) else f"malformed ({type(exc).__name__}: {exc})"
    message = f"{path}: {kind} entry at byte {offset} (decision {check.match.decisions}): {problem}"
    return Verification(
        False,
        check.states,
        check.match.decisions,
        record.status,
        message,
        check.entries,
        record.damage_offset,
        offset,
    )


class _Check:
    """The re-simulation and what of it the record has not yet accounted for."""

    def __init__(self, match: Match) -> None:
        self.match = match
        self.pending: list[dict[str, Any]] = []
        self.started_t = match.time
        self.started_pose = match.sim.pose[:, :2].copy()
        self.ticks = self.states = self.events = self.stats = 0
        self.faults = FaultCheck(match) if match.config.link.enabled else None  # link faults (issue 14)
        self.feed = MatchFeed(match)  # the statistics, re-computed (robosoccer.stats)

    @property
    def entries(self) -> int:
        return self.ticks + self.states + self.events + self.stats + (self.faults.entries if self.faults else 0)

    def entry(self, entry: Mapping[str, Any]) -> None:
        kind = entry["k"]
        if kind == "tick":
            self._tick(entry)
            self.ticks += 1
        elif kind == "state":
            self._at_this_decision(entry)
            _same("state", entry["state"], plain(world_state(self.match)))
            self.states += 1
        elif kind == "event":
            self._at_this_decision(entry)
            self._event(entry["event"])
            self.events += 1
        elif kind == LINK_KIND and self.faults is not None:  # link faults (issue 14)
            try:
                self.faults.entry(entry)
            except FaultMismatchError as exc:
                raise _MismatchError(str(exc)) from None
        elif kind == STATS_KIND:
            self._no_missing_events()
            _same("stats", plain(entry["stats"]), plain(self.feed.result()))
            self.stats += 1
        elif kind in MSL_ENTRY_KINDS:  # MSL base-station input (issue 17): recorded, never fed to the match
            check_msl_entry(entry, self.match.decisions)
        else:
            raise _MismatchError(f"entry kind {kind!r} cannot be verified")

    def end(self, end: Mapping[str, Any], header: Mapping[str, Any]) -> None:
        self._no_missing_events()
        if self.faults is not None:  # link faults (issue 14)
            try:
                self.faults.end()
            except FaultMismatchError as exc:
                raise _MismatchError(str(exc)) from None
        match = self.match
        _same("summary", end["summary"], plain(summary(match)))
        duration = header.get("duration")
        if duration is None and not match.done:
            raise _MismatchError(f"the header says full time, but the record ends at {match.time:.2f} s, before it")
        if duration is not None and not match.done and match.time < float(duration) - _TIME_TOLERANCE_S:
            raise _MismatchError(f"the header says {duration} s, but the record ends at {match.time:.2f} s")

    def _tick(self, entry: Mapping[str, Any]) -> None:
        self._no_missing_events()
        match = self.match
        due = match.decisions + 1
        if entry["tick"] != due:
            raise _MismatchError(f"tick {entry['tick']!r} where tick {due} comes next")
        commands = commands_of(entry)
        if len(commands) != len(match.robots):
            raise _MismatchError(f"{len(commands)} commands for {len(match.robots)} robots")
        self.started_t = match.time
        self.started_pose = match.sim.pose[:, :2].copy()
        if self.faults is not None:  # link faults (issue 14): this decision's senses go down first
            self.faults.decision(match)
        events = match.apply(commands)
        self.feed.after_decision()
        applied = [list(command_fields(command)) for command in match.applied]
        _same("commands", plain(entry["commands"]), plain(applied))
        self.pending = [plain(event.to_dict()) for event in events]

    def _at_this_decision(self, entry: Mapping[str, Any]) -> None:
        tick = entry.get("tick")
        if tick is not None and tick != self.match.decisions:
            raise _MismatchError(f"stamped tick {tick!r}, but it follows decision {self.match.decisions}")

    def _event(self, event: Mapping[str, Any]) -> None:
        kind = event["kind"]
        if kind in REFEREE_KINDS:
            if not self.pending:
                raise _MismatchError(f"the re-simulation's referee emits no {kind!r} event here")
            _same("event", event, self.pending.pop(0))
            return
        self._input_event(event)

    def _input_event(self, event: Mapping[str, Any]) -> None:
        """An event the commands do not carry: at the start of this decision, about a robot there."""
        _same("event.t", event["t"], self.started_t)
        team, number = event.get("team"), event.get("robot")
        if team is None and number is None:
            return
        index = next(
            (i for i, robot in enumerate(self.match.robots) if str(robot.team) == team and robot.number == number), None
        )
        if index is None:
            raise _MismatchError(f"event {event['kind']!r} names robot {team} {number}, which this match does not have")
        if event.get("x") is not None or event.get("y") is not None:
            x, y = (float(v) for v in self.started_pose[index])
            _same("event", {"x": event.get("x"), "y": event.get("y")}, {"x": x, "y": y})

    def _no_missing_events(self) -> None:
        if self.pending:
            missing = self.pending[0]
            raise _MismatchError(
                f"the record lacks the re-simulation's {missing['kind']!r} event at t = {missing['t']!r} s"
            )


def _same(path: str, recorded: Any, actual: Any) -> None:
    """Raise `_MismatchError` naming the first field where ``recorded`` and ``actual`` differ."""
    difference = _difference(path, recorded, actual)
    if difference is not None:
        raise _MismatchError(difference)


def _difference(path: str, recorded: Any, actual: Any) -> str | None:  # noqa: PLR0911 - one exit per shape
    if isinstance(recorded, dict) and isinstance(actual, dict):
        for key in sorted(set(recorded) | set(actual)):
            if key not in actual:
                return f"{path}.{key}: recorded {recorded[key]!r}, which the re-simulation does not have"
            if key not in recorded:
                return f"{path}.{key}: not recorded (re-simulated {actual[key]!r})"
            found = _difference(f"{path}.{key}", recorded[key], actual[key])
            if found is not None:
                return found
        return None
    if isinstance(recorded, list) and isinstance(actual, list):
        if len(recorded) != len(actual):
            return f"{path}: recorded {len(recorded)} values, re-simulated {len(actual)}"
        for index, (a, b) in enumerate(zip(recorded, actual, strict=True)):
            found = _difference(f"{path}[{index}]", a, b)
            if found is not None:
                short = len(recorded) <= 5 and not any(isinstance(v, list | dict) for v in recorded)
                return f"{path}: recorded {recorded!r}, re-simulated {actual!r}" if short else found
        return None
    if _bits(recorded) == _bits(actual):
        return None
    return f"{path}: recorded {recorded!r}, re-simulated {actual!r}"


def _bits(value: Any) -> tuple[type, Any]:
    """A key equal for two scalars only if they have the same type and, for floats, the same bits."""
    if isinstance(value, float):
        return float, struct.pack("<d", value)
    return type(value), value
