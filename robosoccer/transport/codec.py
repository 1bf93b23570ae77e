"""The codec of the zenoh link: versioned, typed messages and the one place bytes become them.

Every payload is one JSON object (UTF-8) with a protocol version ``"v"`` and a ``"kind"``:

    kind      key                                   message
    "cmd"     robosoccer/<match>/<team>/<n>/cmd     `CommandMessage`  main controller → motion layer
    "sense"   robosoccer/<match>/<team>/<n>/sense   `SenseMessage`    motion layer → main controller
    "info"    reply on robosoccer/.../<n>/info      `InfoMessage`     handshake (static facts)
    "referee" robosoccer/<match>/referee            `RefereeMessage`  referee state and events
    "world"   robosoccer/<match>/world              `WorldMessage`    ground truth for viewers

JSON because any language reads it and msgspec makes it cheap (about 1 µs per command, far
below the 0.2 ms hop). Units are the real link's: a command is in the paper's units (degrees,
rpm); sense, referee and world are SI (m, rad CCW, s). docs/protocol.md is the full reference.

`decode` (and the per-kind `decode_command` etc.) is the only way bytes become messages. It
returns a valid message or raises `DecodeError` — nothing else — for anything that is not
exactly a message of this version: bytes that are not JSON, missing, unknown or mistyped
fields, an unknown kind or version, a payload over `MAX_MESSAGE_BYTES`, numbers out of range.
JSON has no NaN or infinity (an overflowing literal such as 1e999 is rejected too), so no
non-finite number can come out of the decoder; a command additionally passes `Command`'s
range checks, so what reaches the motion layer is always a valid `Command`.
"""

from __future__ import annotations

import math
import re
from typing import Any, Final, TypeVar, Union

import msgspec

from robosoccer.command import Command, CommandError
from robosoccer.fault import FAULT_KINDS, MAX_DETAIL
from robosoccer.game import Event, GameState
from robosoccer.sense import BallView, MatchInfo, MateView, OpponentView, RefereeView, Sense
from robosoccer.transport.keys import MATCH_ID_PATTERN, TEAMS
from robosoccer.view import RobotFrame, WorldView

PROTOCOL_VERSION: Final = 1
"""The ``"v"`` of every message this codec writes and the only one it reads."""
MAX_MESSAGE_BYTES: Final = 65_536
"""Largest payload the decoder accepts, bytes (an 11 v 11 world message is about 6 kB)."""
MAX_ROBOT_NUMBER: Final = 10
"""Robots are numbered 0..10 (`MatchConfig` allows 1..11 per team)."""
MAX_SEQ: Final = 2**64 - 1
"""Sequence numbers and ticks are unsigned 64-bit integers."""
FAULTS: Final = ("", *FAULT_KINDS)
"""A command's ``fault``: none, or a `robosoccer.fault.Fault` kind (the strategy raised, returned
something not a command, or ran out of time)."""
CLOCKS: Final = ("lockstep", "realtime")
_ENTROPY = re.compile(r"[0-9]{1,80}")

# The reasons a `DecodeError` gives (``DecodeError.reason``), one counter each on the link.
OVERSIZED: Final = "oversized"
MALFORMED: Final = "malformed"
VERSION: Final = "version"
OUT_OF_RANGE: Final = "out_of_range"


class DecodeError(ValueError):
    """Bytes that are not a valid message of this protocol version.

    ``reason`` is one of ``"oversized"``, ``"malformed"`` (not JSON, wrong shape, wrong types,
    unknown kind), ``"version"`` (another ``v``) and ``"out_of_range"`` (well-typed but a
    value outside its documented range).
    """

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(f"{reason}: {message}")
        self.reason = reason


class _Message(msgspec.Struct, frozen=True, forbid_unknown_fields=True, tag_field="kind"):
    v: int
    match: str


class CommandMessage(_Message, frozen=True, tag="cmd"):
    """A main controller's motion command for one decision (paper units).

    ``seq`` strictly increases per robot over a controller's session; ``tick`` is the index of
    the sense it answers. ``heading`` deg and ``speed`` rpm per state as in `Command`.
    ``fault``/``detail`` (optional) report a strategy failure (`robosoccer.fault.Fault`); the
    simulator then ignores the command fields: for the robot's motion layer it is no valid
    command (its latch keeps the last one until the watchdog).
    """

    team: str
    robot: int
    seq: int
    tick: int
    state: int
    heading: float
    speed: float
    handler: bool
    kick: float = 0.0
    fault: str = ""
    detail: str = ""

    def command(self) -> Command:
        """The motion `Command` (already validated by the decoder)."""
        return Command(self.state, self.heading, self.speed, self.handler, self.kick)


class BallWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    visible: bool
    x: float
    y: float
    bearing: float
    distance: float
    age: float | None
    """Seconds since last seen; null = never seen (``math.inf`` in `BallView`)."""


class MateWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    number: int
    x: float
    y: float
    heading: float
    has_ball: bool


class OpponentWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    x: float
    y: float


class RefereeWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    mode: str
    own_score: int
    opponent_score: int
    clock: float
    half: int
    restart: str | None
    restart_spot: tuple[float, float] | None
    stopped: bool


class SenseMessage(_Message, frozen=True, tag="sense"):
    """One robot's `Sense` for decision ``tick`` (team frame, SI), plus its address."""

    team: str
    robot: int
    tick: int
    t: float
    x: float
    y: float
    heading: float
    has_ball: bool
    ball: BallWire
    mates: tuple[MateWire, ...]
    opponents: tuple[OpponentWire, ...]
    referee: RefereeWire
    battery_level: float
    """The robot's battery, percent of a full charge, 0–100."""

    def sense(self) -> Sense:
        b, r = self.ball, self.referee
        return Sense(
            t=self.t,
            number=self.robot,
            x=self.x,
            y=self.y,
            heading=self.heading,
            has_ball=self.has_ball,
            ball=BallView(b.visible, b.x, b.y, b.bearing, b.distance, math.inf if b.age is None else b.age),
            mates=tuple(MateView(m.number, m.x, m.y, m.heading, m.has_ball) for m in self.mates),
            opponents=tuple(OpponentView(o.x, o.y) for o in self.opponents),
            referee=RefereeView(
                r.mode, r.own_score, r.opponent_score, r.clock, r.half, r.restart, r.restart_spot, r.stopped
            ),
            battery_level=self.battery_level,
        )


class RngSeed(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """numpy `SeedSequence(int(entropy), spawn_key=spawn_key)`: the strategy's own generator."""

    entropy: str
    spawn_key: tuple[int, ...]


class InfoMessage(_Message, frozen=True, tag="info"):
    """The handshake reply on ``.../<n>/info``: what a main controller needs before tick 0."""

    team: str
    robot: int
    clock: str
    decision_hz: int
    deadline: float
    """Lockstep: wall seconds the simulator waits for each decision's command."""
    watchdog: float
    """Seconds without a valid command after which the motion layer stops the robot."""
    strategy: str
    """The strategy spec the match file names for this team (informative)."""
    match_info: MatchInfo
    rng: RngSeed


class ScoreWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    cyan: int
    magenta: int


class GameStateWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """`GameState.to_dict` (world frame)."""

    mode: str
    score: ScoreWire
    clock: float
    half: int
    next_mode: str | None
    restart_team: str | None
    restart_spot: tuple[float, float] | None
    mode_time: float
    last_touch: tuple[str, int] | None
    ball_start: tuple[float, float] | None


class EventWire(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """`Event.to_dict` (world frame)."""

    t: float
    kind: str
    team: str | None
    robot: int | None
    x: float | None
    y: float | None
    detail: str


class RefereeMessage(_Message, frozen=True, tag="referee"):
    """The game state after decision ``tick`` and the events of that decision."""

    tick: int
    t: float
    state: GameStateWire
    events: tuple[EventWire, ...]


class WorldMessage(_Message, frozen=True, tag="world"):
    """`WorldView` after decision ``tick`` (world frame, SI; commands in paper units)."""

    tick: int
    t: float
    robots: tuple[RobotFrame, ...]
    ball_x: float
    ball_y: float
    score: tuple[int, int]
    mode: str
    clock: float
    half: int
    last_call: str

    def view(self) -> WorldView:
        return WorldView(
            self.t, self.robots, self.ball_x, self.ball_y, self.score, self.mode, self.clock, self.half,
            self.last_call,
        )


Message = Union[CommandMessage, SenseMessage, InfoMessage, RefereeMessage, WorldMessage]  # noqa: UP007 — msgspec needs a runtime union
"""Any message of the protocol."""

_ENCODER = msgspec.json.Encoder()
_DECODER = msgspec.json.Decoder(Message)
_ENVELOPE = msgspec.json.Decoder(dict[str, Any])


# -- encoding -------------------------------------------------------------------------------


def encode(message: Message) -> bytes:
    """The JSON payload of ``message``."""
    return _ENCODER.encode(message)


def command_message(  # noqa: PLR0917 - the address fields in wire order, then the command
    match_id: str, team: str, robot: int, seq: int, tick: int, command: Command, *, fault: str = "", detail: str = ""
) -> CommandMessage:
    return CommandMessage(
        PROTOCOL_VERSION, match_id, team, robot, seq, tick, command.state, command.heading_deg, command.speed_rpm,
        command.handler, command.kick, fault, detail[:MAX_DETAIL],
    )


def sense_message(match_id: str, team: str, tick: int, sense: Sense) -> SenseMessage:
    b, r = sense.ball, sense.referee
    return SenseMessage(
        PROTOCOL_VERSION, match_id, team, sense.number, tick, sense.t, sense.x, sense.y, sense.heading,
        sense.has_ball,
        BallWire(b.visible, b.x, b.y, b.bearing, b.distance, b.age if math.isfinite(b.age) else None),
        tuple(MateWire(m.number, m.x, m.y, m.heading, m.has_ball) for m in sense.mates),
        tuple(OpponentWire(o.x, o.y) for o in sense.opponents),
        RefereeWire(r.mode, r.own_score, r.opponent_score, r.clock, r.half, r.restart, r.restart_spot, r.stopped),
        sense.battery_level,
    )


def referee_message(match_id: str, tick: int, t: float, state: GameState, events: list[Event]) -> RefereeMessage:
    return msgspec.convert(
        {"v": PROTOCOL_VERSION, "kind": "referee", "match": match_id, "tick": tick, "t": t,
         "state": state.to_dict(), "events": [e.to_dict() for e in events]},
        RefereeMessage,
    )


def world_message(match_id: str, tick: int, view: WorldView) -> WorldMessage:
    return WorldMessage(
        PROTOCOL_VERSION, match_id, tick, view.t, view.robots, view.ball_x, view.ball_y, view.score, view.mode,
        view.clock, view.half, view.last_call,
    )


# -- decoding -------------------------------------------------------------------------------


def decode(data: bytes | bytearray | memoryview) -> Message:
    """The message in ``data``, or `DecodeError` (the only exception this raises)."""
    if not isinstance(data, bytes | bytearray | memoryview):
        raise DecodeError(MALFORMED, f"payload must be bytes, got {type(data).__name__}")
    if len(data) > MAX_MESSAGE_BYTES:
        raise DecodeError(OVERSIZED, f"{len(data)} bytes > {MAX_MESSAGE_BYTES}")
    try:
        message = _DECODER.decode(data)
    except (msgspec.DecodeError, msgspec.ValidationError) as exc:
        raise DecodeError(_version_or(MALFORMED, data), str(exc)) from None
    except RecursionError:  # pragma: no cover - msgspec bounds nesting itself; kept as a guard
        raise DecodeError(MALFORMED, "nested too deeply") from None
    _check(message)
    return message


def decode_command(data: bytes | bytearray | memoryview) -> CommandMessage:
    """A `CommandMessage`, or `DecodeError` (also for a valid message of another kind)."""
    return _expect(decode(data), CommandMessage)


def decode_sense(data: bytes | bytearray | memoryview) -> SenseMessage:
    return _expect(decode(data), SenseMessage)


def decode_info(data: bytes | bytearray | memoryview) -> InfoMessage:
    return _expect(decode(data), InfoMessage)


def decode_referee(data: bytes | bytearray | memoryview) -> RefereeMessage:
    return _expect(decode(data), RefereeMessage)


def decode_world(data: bytes | bytearray | memoryview) -> WorldMessage:
    return _expect(decode(data), WorldMessage)


_M = TypeVar("_M", CommandMessage, SenseMessage, InfoMessage, RefereeMessage, WorldMessage)


def _expect(message: Message, kind: type[_M]) -> _M:
    if not isinstance(message, kind):
        raise DecodeError(MALFORMED, f"expected a {kind.__name__}, got {type(message).__name__}")
    return message


def _version_or(reason: str, data: bytes | bytearray | memoryview) -> str:
    """``"version"`` if ``data`` is a JSON object whose ``v`` is not ours, else ``reason``."""
    try:
        envelope = _ENVELOPE.decode(data)
    except (msgspec.DecodeError, msgspec.ValidationError, RecursionError):
        return reason
    v = envelope.get("v")
    return VERSION if "v" in envelope and not (type(v) is int and v == PROTOCOL_VERSION) else reason


def _fail(reason: str, message: str) -> None:
    raise DecodeError(reason, message)


def _check_int(name: str, value: int, low: int, high: int) -> None:
    if not low <= value <= high:
        _fail(OUT_OF_RANGE, f"{name} {value} out of range {low}..{high}")


def _check_address(match_id: str, team: str | None, robot: int | None) -> None:
    if not MATCH_ID_PATTERN.fullmatch(match_id):
        _fail(MALFORMED, f"match {match_id[:80]!r} is not a valid match id")
    if team is not None and team not in TEAMS:
        _fail(MALFORMED, f"team must be one of {TEAMS}, got {team[:80]!r}")
    if robot is not None:
        _check_int("robot", robot, 0, MAX_ROBOT_NUMBER)


def _check(message: Message) -> None:
    """Checks the types cannot express: version, ranges, enumerations."""
    if message.v != PROTOCOL_VERSION:
        _fail(VERSION, f"version {message.v}, this codec speaks {PROTOCOL_VERSION}")
    if isinstance(message, CommandMessage):
        _check_address(message.match, message.team, message.robot)
        _check_int("seq", message.seq, 0, MAX_SEQ)
        _check_int("tick", message.tick, 0, MAX_SEQ)
        if message.fault not in FAULTS:
            _fail(MALFORMED, f"fault must be one of {FAULTS}, got {message.fault[:80]!r}")
        if len(message.detail) > MAX_DETAIL:
            _fail(MALFORMED, f"detail longer than {MAX_DETAIL} characters")
        try:
            message.command()
        except CommandError as exc:
            _fail(OUT_OF_RANGE, str(exc))
    elif isinstance(message, SenseMessage):
        _check_address(message.match, message.team, message.robot)
        _check_int("tick", message.tick, 0, MAX_SEQ)
        if message.ball.age is not None and message.ball.age < 0:
            _fail(OUT_OF_RANGE, "ball.age must be >= 0 or null")
        if not 0.0 <= message.battery_level <= 100.0:
            _fail(OUT_OF_RANGE, "battery_level must be in [0, 100] percent")
    elif isinstance(message, InfoMessage):
        _check_address(message.match, message.team, message.robot)
        if message.clock not in CLOCKS:
            _fail(MALFORMED, f"clock must be one of {CLOCKS}")
        if message.decision_hz <= 0 or message.deadline <= 0 or message.watchdog <= 0:
            _fail(OUT_OF_RANGE, "decision_hz, deadline and watchdog must be > 0")
        if not _ENTROPY.fullmatch(message.rng.entropy) or any(k < 0 for k in message.rng.spawn_key):
            _fail(MALFORMED, "rng.entropy must be decimal digits and rng.spawn_key integers >= 0")
    else:
        _check_address(message.match, None, None)
        _check_int("tick", message.tick, 0, MAX_SEQ)
