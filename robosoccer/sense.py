"""`Sense`: what one robot's main controller knows at a decision, in its own team's frame.

Team frame: the team always attacks +x; origin at the centre spot; angles counter-clockwise in
radians, 0 = facing the opponents' goal. A strategy trained as cyan therefore plays as magenta
unchanged. Distances in metres, times in seconds.

These are the real robot's inputs (paper §II.A): the compass, the pan/tilt camera's view of the
ball, the two IR ball sensors, plus what MSL teams add: a self-localisation estimate, teammates'
shared positions, opponents in view, and the referee box.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class BallView:
    """The camera's view of the ball. When not ``visible`` the numbers are the last known ones
    aged by ``age`` seconds (or zeros if never seen)."""

    visible: bool
    x: float
    """Estimated ball position, team frame, m."""
    y: float
    bearing: float
    """Direction of the ball from the robot's facing, rad CCW (positive = to the left)."""
    distance: float
    """Distance from the robot's centre to the ball's centre, m."""
    age: float = 0.0
    """Seconds since the ball was last seen (0 when visible)."""


@dataclass(frozen=True, slots=True)
class MateView:
    """A teammate's shared self-localisation (team frame)."""

    number: int
    x: float
    y: float
    heading: float
    has_ball: bool


@dataclass(frozen=True, slots=True)
class OpponentView:
    """An opponent robot the camera sees (team frame, m)."""

    x: float
    y: float


@dataclass(frozen=True, slots=True)
class RefereeView:
    """The referee box as the robot hears it."""

    mode: str
    """Play mode name, e.g. "play", "kick_off", "throw_in", "stopped" (see `robosoccer.game`)."""
    own_score: int
    opponent_score: int
    clock: float
    """Seconds played in this half."""
    half: int
    restart: str | None
    """Who takes the pending restart: "own", "opponent", or None."""
    restart_spot: tuple[float, float] | None
    """Where the ball is put for the restart, team frame, m."""
    stopped: bool
    """True while the referee holds every robot in state 0."""


@dataclass(frozen=True, slots=True)
class Sense:
    """One robot's inputs for one decision."""

    t: float
    """Match time, s."""
    number: int
    """This robot's number in its team (0 is the goalkeeper)."""
    x: float
    """Self-localisation estimate, team frame, m."""
    y: float
    heading: float
    """Facing, rad CCW in the team frame (0 = toward the opponents' goal); from the compass."""
    has_ball: bool
    """Both IR sensors see a ball in the handler."""
    ball: BallView
    mates: tuple[MateView, ...]
    opponents: tuple[OpponentView, ...]
    referee: RefereeView
    battery_level: float = 100.0
    """This robot's battery, percent of a full charge (0–100): what its firmware reads off the
    pack (`robosoccer.physics.battery`; MSL's ``batteryLevel``)."""


@dataclass(frozen=True, slots=True)
class MatchInfo:
    """Static facts a main controller gets once, at reset (team frame, SI units)."""

    team: str
    """"cyan" or "magenta"."""
    number: int
    """This robot's number (0 is the goalkeeper)."""
    team_size: int
    pitch_length: float
    pitch_width: float
    goal_width: float
    penalty_area_depth: float
    penalty_area_width: float
    decision_hz: int
    robot_radius: float
    seat_x: float
    """Body-frame x of a held ball's centre, m."""
    ball_radius: float
    wheel_radius: float
    """For converting wheel rpm to chassis speed: v = rpm·2π/60·r (state 1, any heading)."""
