"""The game's shared vocabulary: teams, play modes, events, game state, snapshots, match rules.

The match loop, the strategies and the referee all speak these types; none of them depends on
the engine. Everything is SI and in the world frame of `robosoccer.pitch` (origin at the centre
spot, x along the pitch, angles counter-clockwise).

Robots are numbered 0..n−1 within their team; the goalkeeper is the robot a `RobotView` flags
with ``is_goalkeeper`` (where no view says, number `GOALKEEPER_NUMBER`, 0).

Play modes and the flow between them (RoboCup MSL, simplified; the referee's
`referee.state_machine.advance` is the one function that moves a `GameState`)::

    STOPPED --(restart_delay elapsed: "restart_signal")--> the pending restart mode
    KICK_OFF / THROW_IN / GOAL_KICK / CORNER / FREE_KICK / DROPPED_BALL
            --(ball travelled kickoff_travel: "kick_off_taken" / "restart_taken",
               or restart_timeout elapsed: "restart_timeout")--> PLAY
    PLAY / restart modes --(goal, ball out, foul)--> STOPPED (with the pending restart)
    PLAY --(ball stuck)--> STOPPED (pending DROPPED_BALL)
    any mode but the breaks --(half over)--> HALF_TIME --(break over)--> STOPPED (kick-off)
                                          or FULL_TIME (terminal)

``STOPPED`` is MSL's "stop" before the start signal: robots are held (state 0) and may be
moved to their `placements`. In a restart mode the start signal has been given: everyone may
move, only the restarting team may touch the ball until it is in play.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from enum import StrEnum
from typing import Any, TypeVar

from robosoccer.config import require

_LARGEST = sys.float_info.max
"""The largest finite float: ``0 <= v <= _LARGEST`` is ``math.isfinite(v) and v >= 0``."""

GOALKEEPER_NUMBER = 0
"""The robot number that keeps goal when nothing else says so."""

_T = TypeVar("_T")


def slot_constructor(cls: type[_T], *, unchecked: bool = False) -> Callable[..., _T]:
    """A faster ``cls(*values)`` for a frozen slots dataclass without ``__post_init__`` whose
    ``__init__`` takes just its init fields. Arguments are positional, in field order; fields
    outside ``__init__`` get their (plain) default. The object is the same, field by field.
    With ``unchecked`` the class may have a ``__post_init__``, which is *not* run: for callers
    whose values are already valid (`GameState.with_times`).

    A frozen ``__init__`` stores every field through ``object.__setattr__``. Here the object is
    born an instance of a plain *twin* class with the same slots — same names, hence the same
    memory layout — filled by ordinary attribute stores, then given its real class
    (``obj.__class__ = cls``, which CPython allows between classes of one layout): about a third
    of the cost. The twin is tried once here; if the object it makes does not read back every
    value through ``cls``, each slot is filled through its descriptor instead (half the cost of
    ``__init__``)."""
    fields = dataclasses.fields(cls)  # type: ignore[arg-type]
    names = [f.name for f in fields if f.init]
    require(
        "__slots__" in cls.__dict__
        and (unchecked or not hasattr(cls, "__post_init__"))
        and list(inspect.signature(cls).parameters) == names,
        f"{cls.__name__} must be a slots dataclass taking just its fields, without __post_init__",
    )
    fixed = {f.name: f.default for f in fields if not f.init}
    require(dataclasses.MISSING not in fixed.values(), f"{cls.__name__}'s non-init fields need plain defaults")
    scope: dict[str, Any] = {"_new": object.__new__, "_cls": cls}
    scope["_twin"] = type(f"_{cls.__name__}Twin", (), {"__slots__": cls.__dict__["__slots__"]})
    scope.update({f"_fixed_{name}": value for name, value in fixed.items()})
    values = {**{name: name for name in names}, **{name: f"_fixed_{name}" for name in fixed}}
    """Each slot's value in the generated code: an argument, or a default from the scope."""
    header = f"def make({', '.join(names)}):\n"
    stores = "".join(f"    obj.{name} = {value}\n" for name, value in values.items())
    make = _compile_maker(f"{header}    obj = _new(_twin)\n{stores}    obj.__class__ = _cls\n    return obj\n", scope)
    if not _builds(make, cls, names, fixed):
        scope.update({f"_set_{name}": cls.__dict__[name].__set__ for name in values})
        stores = "".join(f"    _set_{name}(obj, {value})\n" for name, value in values.items())
        make = _compile_maker(f"{header}    obj = _new(_cls)\n{stores}    return obj\n", scope)
    make.__doc__ = f"``{cls.__name__}(*values)``, faster (see `slot_constructor`)."
    return make


def _compile_maker(source: str, scope: dict[str, Any]) -> Callable[..., Any]:
    """The function ``make`` defined by ``source``, with ``scope`` as its globals."""
    exec(source, scope)
    maker: Callable[..., Any] = scope["make"]
    return maker


def _builds(make: Callable[..., Any], cls: type, names: Sequence[str], fixed: dict[str, Any]) -> bool:
    """Whether ``make`` returns a ``cls`` holding the values it was given (and ``fixed``'s)."""
    given = [object() for _ in names]
    try:
        obj = make(*given)
    except TypeError:  # the twin's layout was refused
        return False
    expected = {**dict(zip(names, given, strict=True)), **fixed}
    return type(obj) is cls and all(getattr(obj, name) is value for name, value in expected.items())


class Team(StrEnum):
    """The two teams, in MSL colours. Ordering (cyan first) is used for deterministic ties."""

    CYAN = "cyan"
    MAGENTA = "magenta"

    @property
    def other(self) -> Team:
        return Team.MAGENTA if self is Team.CYAN else Team.CYAN

    @property
    def order(self) -> int:
        """0 for cyan, 1 for magenta: the team's position in score tuples and in ties."""
        return 0 if self is Team.CYAN else 1


def attack_direction(team: Team, half: int) -> int:
    """+1 if ``team`` attacks the goal at +x in ``half`` (1 or 2), else −1.

    Cyan attacks +x in the first half and −x in the second; magenta the opposite. A team's own
    goal is at side ``-attack_direction(team, half)``.
    """
    if half not in (1, 2):
        raise ValueError(f"half must be 1 or 2, got {half!r}")
    forward = 1 if team is Team.CYAN else -1
    return forward if half == 1 else -forward


def own_goal_side(team: Team, half: int) -> int:
    """The side (+1 / −1) of ``team``'s own goal in ``half``."""
    return -attack_direction(team, half)


def team_attacking(side: int, half: int) -> Team:
    """The team that attacks the goal at ``side`` (+1 / −1) in ``half``."""
    return Team.CYAN if attack_direction(Team.CYAN, half) == side else Team.MAGENTA


class PlayMode(StrEnum):
    """What the game is doing (MSL referee box commands, simplified)."""

    STOPPED = "stopped"
    """Ball dead before a restart: robots held in state 0 and placed; lasts restart_delay."""
    KICK_OFF = "kick_off"
    """Start signal given for a kick-off from the centre spot."""
    THROW_IN = "throw_in"
    """Start signal given for a throw-in (taken as a kick from the touch line)."""
    GOAL_KICK = "goal_kick"
    """Start signal given for a goal kick from the defenders' goal area."""
    CORNER = "corner"
    """Start signal given for a corner kick from the corner."""
    FREE_KICK = "free_kick"
    """Start signal given for a free kick at a foul's position."""
    DROPPED_BALL = "dropped_ball"
    """Start signal given for a dropped ball: both teams may play it."""
    PLAY = "play"
    """Ball in play."""
    HALF_TIME = "half_time"
    """Break between the halves (half_time_break); robots held."""
    FULL_TIME = "full_time"
    """Match over; robots held; terminal."""

    @property
    def is_restart(self) -> bool:
        """A restart mode: the start signal has been given, the ball is not yet in play."""
        return self in RESTART_MODES

    @property
    def is_live(self) -> bool:
        """The ball is live (a restart being taken or in play): goals, outs and fouls count."""
        return self in LIVE_MODES

    @property
    def robots_held(self) -> bool:
        """Robots must be held in state 0 (STOPPED, HALF_TIME, FULL_TIME)."""
        return self in (PlayMode.STOPPED, PlayMode.HALF_TIME, PlayMode.FULL_TIME)


RESTART_MODES: frozenset[PlayMode] = frozenset(
    {
        PlayMode.KICK_OFF,
        PlayMode.THROW_IN,
        PlayMode.GOAL_KICK,
        PlayMode.CORNER,
        PlayMode.FREE_KICK,
        PlayMode.DROPPED_BALL,
    }
)
"""Modes in which a restart is being taken."""

LIVE_MODES: frozenset[PlayMode] = RESTART_MODES | {PlayMode.PLAY}
"""Modes in which the ball is live: goals, outs, touches and fouls are judged."""


class EventKind(StrEnum):
    """The kinds of `Event`. Each is a plain string too (``EventKind.GOAL == "goal"``).

    Fields each kind fills (t always; others None unless said):

    - ``touch``: team, robot = the robot that touched the ball last (a new contact); x, y ball.
    - ``goal``: team = the team credited (the one attacking that goal, also for an own goal);
      robot = last toucher's number if known; x, y ball; detail ``"own_goal"`` if the last
      touch was the defenders'.
    - ``ball_out``: team, robot = last toucher (None if unknown); x, y = where the ball crossed,
      on the line; detail ``"touch_line"`` or ``"goal_line"``.
    - ``kick_off_taken`` / ``restart_taken``: team = restarting team; x, y ball.
    - ``restart_timeout``: team = restarting team; x, y ball.
    - ``restart_signal``: team = restarting team; x, y = ball at the signal.
    - ``stuck``: x, y ball.
    - fouls (``dribble_too_far``, ``backward_dribble``, ``illegal_defence``, ``illegal_attack``,
      ``pushing``): team, robot = the offender; x, y = its position; detail says why.
    - ``half_time``, ``full_time``, ``half_started``: nothing else.
    """

    TOUCH = "touch"
    GOAL = "goal"
    BALL_OUT = "ball_out"
    KICK_OFF_TAKEN = "kick_off_taken"
    RESTART_TAKEN = "restart_taken"
    RESTART_TIMEOUT = "restart_timeout"
    RESTART_SIGNAL = "restart_signal"
    STUCK = "stuck"
    DRIBBLE_TOO_FAR = "dribble_too_far"
    BACKWARD_DRIBBLE = "backward_dribble"
    ILLEGAL_DEFENCE = "illegal_defence"
    ILLEGAL_ATTACK = "illegal_attack"
    PUSHING = "pushing"
    HALF_TIME = "half_time"
    FULL_TIME = "full_time"
    HALF_STARTED = "half_started"


TOUCH_LINE = "touch_line"
"""`Event.detail` of a ``ball_out`` over a touch line."""
GOAL_LINE = "goal_line"
"""`Event.detail` of a ``ball_out`` over a goal line (outside the goal)."""

FOUL_KINDS: frozenset[str] = frozenset(
    {
        EventKind.DRIBBLE_TOO_FAR,
        EventKind.BACKWARD_DRIBBLE,
        EventKind.ILLEGAL_DEFENCE,
        EventKind.ILLEGAL_ATTACK,
        EventKind.PUSHING,
    }
)
"""Event kinds that are fouls: each gives a free kick to the other team."""


@dataclass(frozen=True, slots=True)
class Event:
    """Something the referee saw or decided.

    ``t`` is the match time of the snapshot it came from, s (the `Snapshot.t` axis, monotonic
    over the whole match); ``x``, ``y`` are world metres. See `EventKind` for which fields each
    kind fills.
    """

    t: float
    kind: str
    team: Team | None = None
    robot: int | None = None
    x: float | None = None
    y: float | None = None
    detail: str = ""

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict (team as its colour string)."""
        return {
            "t": self.t,
            "kind": str(self.kind),
            "team": None if self.team is None else str(self.team),
            "robot": self.robot,
            "x": self.x,
            "y": self.y,
            "detail": self.detail,
        }


@dataclass(frozen=True, slots=True)
class GameState:
    """Where the game stands. Changed only by `referee.state_machine.advance` and `elapse`.

    The restart fields describe the pending restart in STOPPED and HALF_TIME, the one being
    taken in a restart mode, and are None in PLAY and FULL_TIME.
    """

    mode: PlayMode = PlayMode.STOPPED
    score: tuple[int, int] = (0, 0)
    """Goals (cyan, magenta)."""
    clock: float = 0.0
    """Game time elapsed in this half, s. Runs in PLAY and the restart modes only."""
    half: int = 1
    """1 or 2."""
    next_mode: PlayMode | None = PlayMode.KICK_OFF
    """In STOPPED and HALF_TIME: the restart mode the start signal will begin."""
    restart_team: Team | None = Team.CYAN
    """The team taking the pending or current restart; None for a dropped ball."""
    restart_spot: tuple[float, float] | None = (0.0, 0.0)
    """Where the ball is put for the pending or current restart, world m."""
    mode_time: float = 0.0
    """Time since the current mode began, s (runs in every mode)."""
    last_touch: tuple[Team, int] | None = None
    """(team, number) of the robot that touched the ball last since the ball went dead."""
    ball_start: tuple[float, float] | None = None
    """Ball position at the start signal (restart modes), world m: the kick-off/restart travel
    is measured from here."""

    def __post_init__(self) -> None:
        require(self.half in (1, 2), f"half must be 1 or 2, got {self.half!r}")
        require(len(self.score) == 2 and min(self.score) >= 0, "score must be two counts >= 0")
        require(math.isfinite(self.clock) and self.clock >= 0, "clock must be >= 0")
        require(math.isfinite(self.mode_time) and self.mode_time >= 0, "mode_time must be >= 0")
        pending = self.mode in (PlayMode.STOPPED, PlayMode.HALF_TIME)
        if pending:
            require(self.next_mode in RESTART_MODES, f"{self.mode} needs a restart next_mode")
        else:
            require(self.next_mode is None, f"next_mode must be None in {self.mode}")
        restart = self.next_mode if pending else self.mode
        if restart in RESTART_MODES:
            require(self.restart_spot is not None, f"{restart} needs a restart_spot")
            require(
                (self.restart_team is None) == (restart is PlayMode.DROPPED_BALL),
                "restart_team must be None exactly for a dropped ball",
            )
        elif self.mode in (PlayMode.PLAY, PlayMode.FULL_TIME):
            require(self.restart_team is None and self.restart_spot is None, f"no restart in {self.mode}")

    def goals(self, team: Team) -> int:
        return self.score[team.order]

    def with_times(self, clock: float, mode_time: float) -> GameState:
        """This state with a new ``clock`` and ``mode_time`` (the referee's per-tick `elapse`).

        Equal to ``dataclasses.replace(self, clock=clock, mode_time=mode_time)`` and raises the
        same errors, but re-checks only the two new numbers: every other field is copied from
        ``self``, already validated when it was made. That makes it a few times cheaper, which
        matters because it runs once per referee tick.
        """
        if not 0.0 <= clock <= _LARGEST:  # as __post_init__: finite and >= 0 (NaN fails too)
            raise ValueError("clock must be >= 0")
        if not 0.0 <= mode_time <= _LARGEST:
            raise ValueError("mode_time must be >= 0")
        return _unchecked_state(
            self.mode,
            self.score,
            clock,
            self.half,
            self.next_mode,
            self.restart_team,
            self.restart_spot,
            mode_time,
            self.last_touch,
            self.ball_start,
        )

    @property
    def pending_mode(self) -> PlayMode | None:
        """The restart this state is about: next_mode when stopped, the mode in a restart."""
        if self.mode in (PlayMode.STOPPED, PlayMode.HALF_TIME):
            return self.next_mode
        return self.mode if self.mode.is_restart else None

    @property
    def robots_held(self) -> bool:
        """Every robot must be held in state 0 now (STOPPED, HALF_TIME, FULL_TIME)."""
        return self.mode.robots_held

    def may_move(self, team: Team) -> bool:
        """Whether ``team``'s robots may be driven now (not held)."""
        return not self.robots_held

    def may_touch_ball(self, team: Team) -> bool:
        """Whether ``team`` may play the ball now: in PLAY both, in a restart the restarting
        team (both for a dropped ball), otherwise neither. The referee does not penalise an
        early touch by the other team; strategies should respect this."""
        if self.mode is PlayMode.PLAY:
            return True
        if self.mode.is_restart:
            return self.restart_team is None or self.restart_team is team
        return False

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict."""
        return {
            "mode": str(self.mode),
            "score": {"cyan": self.score[0], "magenta": self.score[1]},
            "clock": self.clock,
            "half": self.half,
            "next_mode": None if self.next_mode is None else str(self.next_mode),
            "restart_team": None if self.restart_team is None else str(self.restart_team),
            "restart_spot": None if self.restart_spot is None else list(self.restart_spot),
            "mode_time": self.mode_time,
            "last_touch": None if self.last_touch is None else [str(self.last_touch[0]), self.last_touch[1]],
            "ball_start": None if self.ball_start is None else list(self.ball_start),
        }


_unchecked_state = slot_constructor(GameState, unchecked=True)
"""``GameState(*values)`` without its checks, for values already known valid (`GameState.with_times`)."""


@dataclass(frozen=True, slots=True, init=False)
class RobotView:
    """One robot as the referee sees it: world pose (m, rad CCW) and velocity (m/s).

    The match builds one per robot every referee tick, so ``__init__`` is written out rather
    than generated: it stores each field straight into its slot — what a generated frozen
    ``__init__`` does through ``object.__setattr__`` — in about half the time. Same signature,
    same result.
    """

    team: Team
    number: int
    x: float
    y: float
    angle: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    has_ball: bool = False
    """The ball handler's IR sensors see the ball."""
    is_goalkeeper: bool = False

    def __init__(  # noqa: PLR0917 - the dataclass's own positional signature
        self,
        team: Team,
        number: int,
        x: float,
        y: float,
        angle: float = 0.0,
        vx: float = 0.0,
        vy: float = 0.0,
        has_ball: bool = False,
        is_goalkeeper: bool = False,
    ) -> None:
        _view_team(self, team)
        _view_number(self, number)
        _view_x(self, x)
        _view_y(self, y)
        _view_angle(self, angle)
        _view_vx(self, vx)
        _view_vy(self, vy)
        _view_has_ball(self, has_ball)
        _view_is_goalkeeper(self, is_goalkeeper)

    @property
    def key(self) -> tuple[Team, int]:
        return (self.team, self.number)


@dataclass(frozen=True, slots=True, init=False)
class Snapshot:
    """The world at one referee tick: time, ball, robots and ball contacts.

    ``t`` is match time, s (monotonic over the match; the referee's timers use it).
    ``touching`` lists the (team, number) of robots in contact with the ball this tick; the
    referee also counts a robot whose ``has_ball`` is true as touching.

    ``__init__`` is written out, as for `RobotView` (one snapshot per tick).
    """

    t: float
    ball_x: float
    ball_y: float
    ball_vx: float = 0.0
    ball_vy: float = 0.0
    robots: tuple[RobotView, ...] = ()
    touching: tuple[tuple[Team, int], ...] = ()
    _holders: tuple[RobotView, ...] | None = field(default=None, init=False, repr=False, compare=False)
    """Cache of `holders` (not part of the snapshot's value: not in init, repr or comparisons)."""

    def __init__(  # noqa: PLR0917 - the dataclass's own positional signature
        self,
        t: float,
        ball_x: float,
        ball_y: float,
        ball_vx: float = 0.0,
        ball_vy: float = 0.0,
        robots: tuple[RobotView, ...] = (),
        touching: tuple[tuple[Team, int], ...] = (),
    ) -> None:
        _snap_t(self, t)
        _snap_ball_x(self, ball_x)
        _snap_ball_y(self, ball_y)
        _snap_ball_vx(self, ball_vx)
        _snap_ball_vy(self, ball_vy)
        _snap_robots(self, robots)
        _snap_touching(self, touching)
        _snap_holders(self, None)

    def robot(self, team: Team, number: int) -> RobotView | None:
        """The view of robot (team, number), or None if it is not in the snapshot."""
        for view in self.robots:
            if view.team is team and view.number == number:
                return view
        return None

    def holders(self) -> tuple[RobotView, ...]:
        """The robots whose ``has_ball`` is set, in (team, number) order, cyan first.

        Several rules need them every tick; they are found once per snapshot and kept.
        """
        held = self._holders
        if held is None:
            found = [v for v in self.robots if v.has_ball]
            if len(found) > 1:
                found.sort(key=_team_number)
            held = tuple(found)
            _snap_holders(self, held)  # a cache: the snapshot's value is unchanged
        return held


def _team_number(view: RobotView) -> tuple[int, int]:
    """Sort key: (team order, number), cyan first."""
    return (view.team.order, view.number)


def _slot_setter(cls: type, name: str) -> Callable[[object, object], None]:
    """The setter of slot ``name`` of ``cls``: stores a field of a frozen slotted dataclass."""
    setter: Callable[[object, object], None] = cls.__dict__[name].__set__
    return setter


_view_team = _slot_setter(RobotView, "team")
_view_number = _slot_setter(RobotView, "number")
_view_x = _slot_setter(RobotView, "x")
_view_y = _slot_setter(RobotView, "y")
_view_angle = _slot_setter(RobotView, "angle")
_view_vx = _slot_setter(RobotView, "vx")
_view_vy = _slot_setter(RobotView, "vy")
_view_has_ball = _slot_setter(RobotView, "has_ball")
_view_is_goalkeeper = _slot_setter(RobotView, "is_goalkeeper")
_snap_t = _slot_setter(Snapshot, "t")
_snap_ball_x = _slot_setter(Snapshot, "ball_x")
_snap_ball_y = _slot_setter(Snapshot, "ball_y")
_snap_ball_vx = _slot_setter(Snapshot, "ball_vx")
_snap_ball_vy = _slot_setter(Snapshot, "ball_vy")
_snap_robots = _slot_setter(Snapshot, "robots")
_snap_touching = _slot_setter(Snapshot, "touching")
_snap_holders = _slot_setter(Snapshot, "_holders")


_MAY_BE_ZERO = frozenset(
    {"half_time_break", "restart_delay", "pushing_time", "contact_margin", "free_kick_line_distance",
     "line_restart_inset"}
)
"""`MatchRules` numbers that may be 0; every other one must be > 0."""


@dataclass(frozen=True, slots=True)
class MatchRules:
    """Referee configuration: durations (s), distances (m), speeds (m/s) and rule toggles.

    Defaults follow the RoboCup MSL rules where they give a number; simulator-only choices
    (a short half-time break, the restart delay) say so.
    """

    half_duration: float = 600.0
    """Playing time per half, s (clock runs in PLAY and restart modes)."""
    half_time_break: float = 5.0
    """Break between halves, s (a simulator needs no 15 min break)."""
    restart_delay: float = 2.0
    """Time from a stoppage to the start signal, s: the robots are held and placed meanwhile."""
    restart_timeout: float = 7.0
    """MSL 7 s rule: after the start signal the ball is in play after this long even if the
    restart was not taken, s."""
    kickoff_travel: float = 0.5
    """Ball travel from its spot that puts a restart's ball in play, m (MSL kick-off rule;
    used for every restart)."""
    stuck_time: float = 15.0
    """Ball moving less than stuck_distance for this long in PLAY → dropped ball, s."""
    stuck_distance: float = 0.5
    """m."""
    dribble_limit: float = 3.0
    """Greatest distance a robot may move from the point it gained the ball while holding it, m."""
    backward_dribble_limit: float = 2.0
    """Greatest accumulated movement against its facing while holding the ball, m."""
    penalty_area_time: float = 10.0
    """Longest continuous stay of the one allowed defender/attacker in a penalty area, s."""
    pushing_speed: float = 0.3
    """Speed toward an opponent in contact above which a robot is pushing, m/s."""
    pushing_time: float = 1.0
    """How long the push must last to be a foul, s."""
    contact_margin: float = 0.02
    """Robots are in contact when their centres are closer than 2·robot_radius + this, m."""
    robot_radius: float = 0.255
    """Footprint radius of a robot, m (the paper's robot: about 0.51 m across)."""
    ball_radius: float = 0.11
    """m (size 5 ball)."""
    opponent_distance: float = 3.0
    """Least distance of the opponents from the ball at a restart, m (MSL)."""
    teammate_distance: float = 2.0
    """Least distance of the restarting team's other robots from the ball, m (MSL kick-off)."""
    dropped_ball_distance: float = 1.0
    """Least distance of every robot from the ball at a dropped ball, m (MSL)."""
    dropped_ball_line_distance: float = 1.0
    """A dropped ball is put at least this far inside the lines, m."""
    free_kick_line_distance: float = 0.5
    """A free kick is put at least this far inside the lines, m (our choice)."""
    line_restart_inset: float = 0.3
    """Throw-ins and corners are put this far inside the lines, m. MSL puts the ball on the
    line; a robot that takes a restart by driving into the ball would push a ball on the line
    straight out again, so ours starts a little inside (our choice)."""
    placement_spacing: float = 0.6
    """Least centre distance between robots in `placements`, m."""
    dribbling_enabled: bool = True
    backward_dribbling_enabled: bool = True
    illegal_defence_enabled: bool = True
    illegal_attack_enabled: bool = True
    pushing_enabled: bool = True
    stuck_enabled: bool = True
    restart_timeout_enabled: bool = True

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if item.type in (bool, "bool"):
                require(isinstance(value, bool), f"{item.name} must be true or false")
                continue
            require(isinstance(value, int | float) and math.isfinite(value), f"{item.name} must be a finite number")
            if item.name in _MAY_BE_ZERO:
                require(value >= 0, f"{item.name} must be >= 0")
            else:
                require(value > 0, f"{item.name} must be > 0")
        require(self.placement_spacing >= 2 * self.robot_radius, "placement_spacing must be >= 2 * robot_radius")
        require(
            self.dropped_ball_distance > self.robot_radius + self.ball_radius,
            "dropped_ball_distance must keep robots off the ball",
        )
        require(
            min(self.teammate_distance, self.opponent_distance) > self.robot_radius + self.ball_radius,
            "restart distances must keep robots off the ball",
        )
