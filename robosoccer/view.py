"""`WorldView`: one moment of a match as viewers see it (renderer, web viewer, zenoh `world`).

World frame (x along the pitch, y across, origin at the centre spot), metres, radians CCW,
seconds. Plain frozen data so it can be drawn, serialised and compared.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any


@dataclass(frozen=True, slots=True)
class RobotFrame:
    """One robot at one moment."""

    team: str
    """"cyan" or "magenta"."""
    number: int
    x: float
    y: float
    angle: float
    state: int
    """Motion state 0–4 the motion layer is executing."""
    has_ball: bool
    command: tuple[float, float, float, float, float]
    """Applied command: state, heading (deg), speed (rpm), handler (0/1), kick (0..1)."""
    wheel_rpm: tuple[float, float, float]
    """True wheel speeds A, B, C, rpm."""
    battery_level: float | None = None
    """Battery charge, percent (0–100); None where it is not known (an MSL log without it)."""


@dataclass(frozen=True, slots=True)
class WorldView:
    """The whole scene at one moment."""

    t: float
    """Match time, s."""
    robots: tuple[RobotFrame, ...]
    ball_x: float
    ball_y: float
    score: tuple[int, int]
    """(cyan, magenta)."""
    mode: str
    """Play mode name (`robosoccer.game.PlayMode` value)."""
    clock: float
    """Seconds played in this half."""
    half: int
    last_call: str
    """The referee's latest event kind, e.g. "goal" ("" before any)."""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)
