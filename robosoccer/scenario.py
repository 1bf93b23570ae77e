"""Scenarios: a match file's ``[scenario]`` — a randomized start, an early end, the learners and rewards.

An academy scenario (``matches/academy/*.toml``, after Google Research Football's academy) is a
match file with a ``[scenario]`` table. `robosoccer.match.Match` starts such a match from a
`ScenarioInitializer` (instead of the kick-off), drawing the random parts from the match's own
scene generator, so a seed fixes the start and no other draw moves; `robosoccer.env` ends the
episode early and rewards it as the table says. Keys (world metres, x toward the goal cyan
attacks — a scenario is played in the first half —, angles in degrees counter-clockwise):

``learners``
    which team(s) the env's agents are by default: "cyan" (default), "magenta" or "both".
``time_limit``
    simulated seconds after which the env truncates the episode (0: none; default 0).
``end_on``
    event kinds that end (terminate) the episode, e.g. ``["goal", "ball_out"]``; any
    `robosoccer.game.EventKind` value, or ``"stopped"``: the referee stops play for any reason
    (a goal, the ball out, a foul, a stuck ball).
``start``
    "play" (default: the ball is in play from the first step) or "kick_off" (the referee's
    stopped kick-off, as a normal match).
``[scenario.ball]``
    ``x``, ``y``: a number, or ``[low, high]`` drawn uniformly; or ``held_by = "cyan_0"``: the
    ball at rest in that robot's handler seat (x, y unused).
``[[scenario.robots]]``
    one table per robot of the match, each robot exactly once: ``robot`` ("cyan_0", …);
    ``x``, ``y`` as for the ball, offsets from the ball if ``relative_to = "ball"``; ``angle_deg``
    (a number or a range, default 0), measured from +x, or added to the direction of the ball
    (``face = "ball"``) or of the centre of the goal the robot attacks (``face = "goal"``);
    ``parked = true``: the env sends this robot state 0 throughout (a robot that is not in the
    drill, standing where it is put, e.g. beyond a touch line).
``[scenario.reward]``
    the env's default reward weights for the scenario (`robosoccer.reward_spec.RewardSpec`
    keys: goal, ball_progress, possession, checkpoints, ball_approach; default goals alone).

Draw order, for reproducibility: the holder (with ``held_by``) or the ball first, then every
robot in file order, each range as one ``rng.uniform`` in the order x, y, angle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from referee import Referee
from robosoccer.config import DAY_S, bounded, check_ranges, require
from robosoccer.game import EventKind, GameState, PlayMode, Team
from robosoccer.reward_spec import RewardSpec
from robosoccer.scene import RobotPose, Scene

Span = float | tuple[float, float]
"""A number, or a (low, high) range drawn uniformly."""

STOPPED_END = "stopped"
"""The ``end_on`` entry meaning: the referee stops play, for whatever reason."""
END_KINDS = frozenset({kind.value for kind in EventKind} | {STOPPED_END})
"""What ``end_on`` may list."""
LEARNERS = ("cyan", "magenta", "both")
STARTS = ("play", "kick_off")
FACES = ("", "ball", "goal")
RELATIVE = ("", "ball")
COORDINATE_BOUND = 50.0
"""Largest |x|, |y| or offset a scenario may state, m (any pitch lies well inside)."""

IN_PLAY = GameState(mode=PlayMode.PLAY, next_mode=None, restart_team=None, restart_spot=None)
"""The game state of ``start = "play"``: the ball live, no restart pending."""


def span_of(value: Span) -> tuple[float, float]:
    """(low, high) of a number (both the number) or a range."""
    return (value, value) if isinstance(value, int | float) else (value[0], value[1])


def _check_span(value: Span, name: str, bound: float) -> None:
    low, high = span_of(value)
    require(all(math.isfinite(v) and abs(v) <= bound for v in (low, high)),
            f"{name} must be finite and within ±{bound:g}, got {value!r}")
    require(low <= high, f"{name} must be [low, high] with low <= high, got {value!r}")


def draw(rng: np.random.Generator, value: Span) -> float:
    """The number itself, or one uniform draw from the range."""
    if isinstance(value, int | float):
        return float(value)
    return float(rng.uniform(value[0], value[1]))


def robot_key(text: str) -> tuple[Team, int] | None:
    """("cyan_0" →) (Team.CYAN, 0), or None if ``text`` names no robot."""
    team, _, number = text.partition("_")
    if team not in (t.value for t in Team) or not number.isdigit():
        return None
    return Team(team), int(number)


@dataclass(frozen=True, slots=True)
class BallStart:
    """Where the ball starts (see the module docstring)."""

    x: Span = 0.0
    y: Span = 0.0
    held_by: str = ""
    """A robot ("cyan_0"): the ball in its handler seat; "" for none."""

    def __post_init__(self) -> None:
        _check_span(self.x, "x", COORDINATE_BOUND)
        _check_span(self.y, "y", COORDINATE_BOUND)
        require(not self.held_by or robot_key(self.held_by) is not None,
                f"held_by must name a robot such as 'cyan_0', got {self.held_by!r}")


@dataclass(frozen=True, slots=True)
class RobotStart:
    """Where one robot starts (see the module docstring)."""

    robot: str
    """"cyan_0", "magenta_1", … (required)"""
    x: Span = 0.0
    y: Span = 0.0
    relative_to: str = ""
    """"" (x, y on the pitch) or "ball" (offsets from the ball)."""
    angle_deg: Span = 0.0
    """Facing, deg CCW: from +x, or added to the ``face`` direction."""
    face: str = ""
    """"" , "ball" or "goal" (the centre of the goal this robot attacks)."""
    parked: bool = False
    """The env holds this robot in state 0 for the whole episode."""

    def __post_init__(self) -> None:
        require(robot_key(self.robot) is not None, f"robot must name a robot such as 'cyan_0', got {self.robot!r}")
        _check_span(self.x, "x", COORDINATE_BOUND)
        _check_span(self.y, "y", COORDINATE_BOUND)
        _check_span(self.angle_deg, "angle_deg", 720.0)
        require(self.relative_to in RELATIVE, f"relative_to must be '' or 'ball', got {self.relative_to!r}")
        require(self.face in FACES, f"face must be '', 'ball' or 'goal', got {self.face!r}")


@dataclass(frozen=True, slots=True)
class ScenarioSpec:
    """A match file's ``[scenario]`` (see the module docstring); without robots, no scenario."""

    learners: str = "cyan"
    time_limit: float = bounded(0.0, 0.0, DAY_S, "s")
    """Simulated seconds to truncation (0: none)."""
    end_on: tuple[str, ...] = ()
    start: str = "play"
    ball: BallStart = field(default_factory=BallStart)
    robots: tuple[RobotStart, ...] = ()
    reward: RewardSpec = field(default_factory=RewardSpec)

    def __post_init__(self) -> None:
        check_ranges(self)
        require(self.learners in LEARNERS, f"learners must be one of {', '.join(LEARNERS)}, got {self.learners!r}")
        require(self.start in STARTS, f"start must be one of {', '.join(STARTS)}, got {self.start!r}")
        unknown = [kind for kind in self.end_on if kind not in END_KINDS]
        require(not unknown, f"end_on: unknown event kind {unknown[0]!r} (known: {', '.join(sorted(END_KINDS))})"
                if unknown else "")
        keys = [start.robot for start in self.robots]
        twice = sorted({k for k in keys if keys.count(k) > 1})
        require(not twice, f"robots: {twice[0] if twice else ''} is placed twice")
        holder = self.ball.held_by
        if holder:
            require(holder in keys, f"ball.held_by: {holder} has no [[scenario.robots]] entry")
            start = self.robots[keys.index(holder)]
            require(start.relative_to != "ball" and start.face != "ball",
                    f"robots: {holder} holds the ball, so it cannot be placed or faced relative to it")

    @property
    def enabled(self) -> bool:
        """Whether the match file has a scenario (it places robots)."""
        return bool(self.robots)

    def parked(self) -> frozenset[tuple[Team, int]]:
        """The robots the env holds in state 0."""
        return frozenset(k for s in self.robots if s.parked and (k := robot_key(s.robot)) is not None)

    def check_players(self, players: int) -> None:
        """`ValueError` unless the robots are exactly those of a match of ``players`` a side."""
        wanted = {f"{team.value}_{n}" for team in Team for n in range(players)}
        placed = {start.robot for start in self.robots}
        missing, extra = sorted(wanted - placed), sorted(placed - wanted)
        require(not missing and not extra,
                f"the robots must be exactly those of {players} a side (missing: {missing}, extra: {extra})")
        learning = set(LEARNERS[:2]) if self.learners == "both" else {self.learners}
        parked_learners = sorted(s.robot for s in self.robots if s.parked and s.robot.partition("_")[0] in learning)
        require(not parked_learners, f"learning robots cannot be parked: {', '.join(parked_learners)}")


@dataclass(frozen=True, slots=True)
class ScenarioInitializer:
    """A `robosoccer.scene.Initializer` drawing a scenario's start (see the module docstring).

    ``pitch_length`` (m) places the goals that ``face = "goal"`` turns toward; ``seat_x`` (m,
    body frame) is where a held ball sits in front of the robot's centre.
    """

    spec: ScenarioSpec
    pitch_length: float
    seat_x: float

    def __call__(self, referee: Referee, rng: np.random.Generator) -> Scene:
        del referee  # the scenario says where everything stands
        spec = self.spec
        poses: dict[tuple[Team, int], tuple[float, float, float]] = {}
        order = list(spec.robots)
        ball: tuple[float, float] | None = None
        if spec.ball.held_by:
            holder = next(s for s in order if s.robot == spec.ball.held_by)
            order.remove(holder)
            x, y, angle = self._pose(holder, rng, (0.0, 0.0))
            poses[self._key(holder)] = (x, y, angle)
            ball = (x + self.seat_x * math.cos(angle), y + self.seat_x * math.sin(angle))
        else:
            ball = (draw(rng, spec.ball.x), draw(rng, spec.ball.y))
        for start in order:
            poses[self._key(start)] = self._pose(start, rng, ball)
        state = IN_PLAY if spec.start == "play" else None
        return Scene(ball, tuple(RobotPose(team, n, *pose) for (team, n), pose in poses.items()), state)

    @staticmethod
    def _key(start: RobotStart) -> tuple[Team, int]:
        key = robot_key(start.robot)
        assert key is not None  # checked by RobotStart
        return key

    def _pose(
        self, start: RobotStart, rng: np.random.Generator, ball: tuple[float, float]
    ) -> tuple[float, float, float]:
        """(x, y, angle rad) of one robot, its numbers drawn in the order x, y, angle."""
        x, y = draw(rng, start.x), draw(rng, start.y)
        if start.relative_to == "ball":
            x, y = x + ball[0], y + ball[1]
        angle = math.radians(draw(rng, start.angle_deg))
        if start.face == "ball":
            angle += math.atan2(ball[1] - y, ball[0] - x)
        elif start.face == "goal":
            goal_x = self.pitch_length / 2 if self._key(start)[0] is Team.CYAN else -self.pitch_length / 2
            angle += math.atan2(-y, goal_x - x)
        return x, y, (angle + math.pi) % (2 * math.pi) - math.pi
