"""`MatchConfig`: everything a match is made of, typed and frozen, with defaults in code.

A match file (`matches/*.toml`) states only what differs from these defaults; unknown keys
raise `ConfigError` naming the key and the file. Tables: ``[rates]`` (`RatesSpec`),
``[robot]`` (`RobotSpec`, nested ``[robot.motor]`` etc.), ``[ball]`` (`BallSpec`),
``[rules]`` (`MatchRules`, nested ``[rules.events]``), ``[link]`` (`LinkFaultsSpec`, nested
``[link.downlink]``/``[link.uplink]``), ``[scenario]`` (`robosoccer.scenario.ScenarioSpec`: an
academy scenario's randomized start, early end, learners and rewards); top-level keys below. The referee's
sizes of robots and ball are `bodies`, read from ``[robot]`` and ``[ball]``.
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from robosoccer.ball import BallSpec
from robosoccer.config import DAY_S, ConfigError, FieldValueError, bounded, check_ranges, load_toml, override, require
from robosoccer.game import HANDLER_COVER_LIMIT, Bodies, MatchRules
from robosoccer.link_faults.spec import LinkFaultsSpec
from robosoccer.msl.spec import RefboxSpec
from robosoccer.perception_spec import PERCEPTIONS
from robosoccer.pitch import PITCHES, PitchSpec
from robosoccer.rates import RatesSpec
from robosoccer.robot.spec import RobotSpec
from robosoccer.scenario import ScenarioSpec

MATCHES_DIR = Path(__file__).resolve().parent.parent / "matches"
"""The bundled match files."""
MAX_PLAYERS = 11
NAME_PATTERN = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,63}")
"""A match name: it becomes a zenoh key chunk and part of the record's file name, so no
separators, wildcards or spaces, and at most 64 characters."""


@dataclass(frozen=True, slots=True)
class MatchConfig:
    """A whole match. SI units; names of presets are strings."""

    name: str = "match"
    """Shown in summaries and used as the zenoh namespace."""
    pitch: str = "msl"
    """Pitch preset (`robosoccer.pitch.PITCHES`)."""
    players: int = bounded(3, 1, MAX_PLAYERS)
    """Robots per team, 1..11 (robot 0 keeps goal)."""
    cyan: str = "team"
    """Strategy spec of the cyan team (registered name or module:Class)."""
    magenta: str = "chaser"
    """Strategy spec of the magenta team."""
    perception: str = "ideal"
    """Perception preset (`robosoccer.perception_spec.PERCEPTIONS`)."""
    state_every: float = bounded(1.0, 0.0, DAY_S, "s", open_low=True)
    """Period of the world states written to the record, s."""
    rates: RatesSpec = field(default_factory=RatesSpec)
    robot: RobotSpec = field(default_factory=RobotSpec)
    ball: BallSpec = field(default_factory=BallSpec)
    rules: MatchRules = field(default_factory=MatchRules)
    link: LinkFaultsSpec = field(default_factory=LinkFaultsSpec)
    """The link's faults (``[link]``, `robosoccer.link_faults`); the default has none."""
    refbox: RefboxSpec = field(default_factory=RefboxSpec)
    """Which MSL base station plays which colour under ``play --refbox`` (``[refbox]``, docs/msl.md)."""
    scenario: ScenarioSpec = field(default_factory=ScenarioSpec)
    """An academy scenario (``[scenario]``, `robosoccer.scenario`); the default has none."""

    def __post_init__(self) -> None:
        require(self.pitch in PITCHES, f"pitch must be one of {sorted(PITCHES)}, got {self.pitch!r}")
        require(self.perception in PERCEPTIONS, f"perception must be one of {sorted(PERCEPTIONS)}")
        check_ranges(self)
        require(isinstance(self.players, int), f"players must be an integer, got {self.players!r}")
        require(
            NAME_PATTERN.fullmatch(self.name) is not None,
            f"name must be 1..64 letters, digits, '_', '-' or '.', got {self.name[:64]!r}",
        )
        mouth = self.robot.handler.mouth_width
        if not mouth < 2 * self.ball.radius:  # a held ball sits between the lips (`RobotSpec.seat_x`)
            message = f"mouth_width must be < the ball's diameter {2 * self.ball.radius:g} m, got {mouth:g}"
            raise FieldValueError("robot.handler", message)
        # set pieces (issue 12): MSL lets the robot's hull cover at most a third of a held ball
        cover = self.bodies().ball_cover(self.robot.seat_x(self.ball.radius))
        if cover > HANDLER_COVER_LIMIT:
            message = (
                f"mouth_width {mouth:g} m lets the robot's hull cover {cover:.2f} of a held ball's diameter;"
                f" MSL allows at most 1/3 (mouth_width <= {2 * self.ball.radius * math.sqrt(8) / 3:.4g} m"
                f" for ball.radius {self.ball.radius:g} m)"
            )
            raise FieldValueError("robot.handler", message)
        try:
            self.rules.check_bodies(self.bodies())
        except ValueError as exc:  # the distances are [rules] keys: name that table
            sizes = f"robot.radius {self.robot.radius:g} m, ball.radius {self.ball.radius:g} m"
            raise FieldValueError("rules", f"{exc} ({sizes})") from exc
        if self.scenario.enabled:
            try:
                self.scenario.check_players(self.players)
            except ValueError as exc:
                raise FieldValueError("scenario.robots", str(exc)) from exc

    def bodies(self) -> Bodies:
        """The robots' and the ball's radii as the referee judges with them: the specs' own."""
        return Bodies(self.robot.radius, self.ball.radius, self.robot.front_x)

    def pitch_spec(self) -> PitchSpec:
        return PITCHES[self.pitch]

    def to_dict(self) -> dict[str, Any]:
        """The fully resolved config as plain data (for the record header); ``link`` only when
        it has faults and ``refbox`` only when set, so a match without them writes the header it
        always wrote."""
        table = dataclasses.asdict(self)
        if not self.link.enabled:
            del table["link"]
        if self.refbox.is_default:  # likewise: a match file without [refbox] writes the old header
            del table["refbox"]
        if not self.scenario.enabled:  # and without [scenario]
            del table["scenario"]
        return table


def find_match_file(name_or_path: str) -> Path:
    """A match file path, or the bundled ``matches/<name>.toml`` (``academy/empty_goal`` is
    ``matches/academy/empty_goal.toml``); a name no file system accepts
    (a NUL in it, too long) is a `ConfigError` like a missing file."""
    path = Path(name_or_path)
    try:
        if path.suffix == ".toml" and path.exists():
            return path
        bundled = MATCHES_DIR / f"{name_or_path.removesuffix('.toml')}.toml"
        if bundled.exists():
            return bundled
        if path.exists():
            return path
    except (OSError, ValueError) as exc:
        raise ConfigError(f"no match file {name_or_path[:80]!r}: {getattr(exc, 'strerror', None) or exc}") from exc
    names = (file.relative_to(MATCHES_DIR).with_suffix("").as_posix() for file in MATCHES_DIR.rglob("*.toml"))
    known = ", ".join(sorted(names))
    raise ConfigError(f"no match file '{name_or_path}' (bundled: {known})")


def load_match(name_or_path: str, **overrides: Any) -> MatchConfig:
    """Load a match file (path or bundled name) over the defaults, then keyword overrides."""
    path = find_match_file(name_or_path)
    table = load_toml(path)
    table.setdefault("name", path.stem)
    config = override(MatchConfig(), table, source=path)
    if overrides:
        config = override(config, {k: v for k, v in overrides.items() if v is not None}, source="command line")
    return config
