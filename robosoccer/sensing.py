"""Sensing: ground truth → each robot's `Sense`, in its own team's frame, ideal or realistic.

`PerceptionSpec` presets: ``ideal`` (ground truth, everything seen) and ``realistic`` (the
paper's pan/tilt camera: the ball is seen only within the head's field of regard and range and
when no robot stands in the line of sight; noisy bearing and distance; a noisy compass and
self-localisation; opponents seen like the ball). Noise comes from the generator handed in.

Team frame: each team attacks +x (see `robosoccer.sense`); every value is turned into a
team's frame by `robosoccer.game.frame` (`to_team_frame`, `angle_to_team_frame`). The presets
and their spec are configuration: `robosoccer.perception_spec`.

`Perception.sense` is the match's hot path (every robot, every decision), so it works on plain
Python floats (``pose.tolist()``), builds what a whole team shares once, and takes all of a
decision's noise in one draw, and builds its values with `robosoccer.game.fast`; its output is
the same, bit for bit, as the straightforward per-robot computation.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from robosoccer.game.fast import new_ball_view, new_mate_view, new_opponent_view, new_sense
from robosoccer.game.frame import (
    TAU,
    angle_to_team_frame,
    points_to_team_frame,
    pose_to_team_frame,
    to_team_frame,
    wrap_angle,
)
from robosoccer.perception_spec import PERCEPTIONS, PerceptionSpec
from robosoccer.sense import BallView, MateView, OpponentView, RefereeView, Sense

__all__ = [
    "PERCEPTIONS",
    "TAU",
    "Perception",
    "PerceptionSpec",
    "RobotTruth",
    "angle_to_team_frame",
    "to_team_frame",
]

_T = TypeVar("_T")


@dataclass(frozen=True, slots=True)
class RobotTruth:
    """Ground truth of one robot for sensing, world frame."""

    team: str
    number: int
    x: float
    y: float
    angle: float
    has_ball: bool


def _picker(indices: Sequence[int]) -> Callable[[Sequence[_T]], tuple[_T, ...]]:
    """A function taking ``items`` to ``tuple(items[i] for i in indices)``, fast."""
    if len(indices) >= 2:
        return operator.itemgetter(*indices)
    if indices:
        k = indices[0]
        return lambda items: (items[k],)
    return lambda items: ()


@dataclass(frozen=True, slots=True)
class _Roster:
    """Who is who among the robots being sensed, derived once from their (team, number) list.

    Indices are positions in the robots' order (the order of ``poses`` in `Perception.sense`).
    """

    ids: tuple[tuple[str, int], ...]
    """(team name, number) of each robot."""
    mates: tuple[Callable[[Sequence[MateView]], tuple[MateView, ...]], ...]
    """Per robot: picks, from one `MateView` per robot, those of its team's robots with another
    number, in robots' order."""
    opponents: tuple[tuple[int, ...], ...]
    """Per robot: the robots of the other teams, in robots' order."""
    rivals: dict[str, Callable[[Sequence[Sequence[float]]], tuple[Sequence[float], ...]]]
    """Per team name: picks, from one entry per robot, those of the robots of the other teams."""

    @staticmethod
    def of(ids: Sequence[tuple[str, int]]) -> _Roster:
        ids = tuple(ids)
        mates = tuple(
            _picker([j for j, (team, number) in enumerate(ids) if team == own_team and number != own_number])
            for own_team, own_number in ids
        )
        opponents = tuple(tuple(j for j, (team, _) in enumerate(ids) if team != own_team) for own_team, _ in ids)
        rivals: dict[str, Callable[[Sequence[Sequence[float]]], tuple[Sequence[float], ...]]] = {
            own_team: _picker(seen) for (own_team, _), seen in zip(ids, opponents, strict=True)
        }
        return _Roster(ids, mates, opponents, rivals)


def _exact_mate_views(
    roster: _Roster, poses: Sequence[Sequence[float]], has_ball: Sequence[bool], forwards: Sequence[bool]
) -> list[MateView]:
    """Each robot's `MateView` (team frame) without noise: `Perception._localise`'s views with
    every draw 0, in fewer steps."""
    views = []
    for (_, number), (x, y, angle), holds, forward in zip(roster.ids, poses, has_ball, forwards, strict=True):
        tx, ty, ta = pose_to_team_frame(x + 0.0, y + 0.0, angle + 0.0, forward)
        views.append(new_mate_view(number, tx, ty, ta, holds))
    return views


class Perception:
    """Per-robot sensing with memory (last time and place the ball was seen).

    Noise comes from ``rng`` in a fixed order: for each robot its position (x, y) and compass;
    then for each robot, the ball's distance and bearing if it sees the ball, followed by the
    position (x, y) of each opponent it sees. A spread of 0 draws nothing.
    """

    def __init__(self, spec: PerceptionSpec, robot_radius: float, rng: np.random.Generator, n_robots: int) -> None:
        self.spec = spec
        self.robot_radius = robot_radius
        self.rng = rng
        self.last_ball: list[tuple[float, float] | None] = [None] * n_robots
        self.last_seen: list[float] = [-math.inf] * n_robots
        self.everything_seen = spec.range == math.inf and spec.field_of_regard_deg >= 360.0 and not spec.occlusion
        """Ideal sight: every robot sees the ball and every opponent, with no test to run."""
        self._draws_per = (
            2 * (spec.position_sigma > 0) + (spec.compass_sigma_deg > 0),
            (spec.ball_distance_sigma > 0) + (spec.ball_bearing_sigma_deg > 0),
            2 * (spec.opponent_sigma > 0),
        )
        """How many normal draws a robot, a seen ball and a seen opponent take."""
        self.exact = self.everything_seen and self._draws_per == (0, 0, 0)
        """Ideal sight without noise: `sense` takes its shortcut, `_sense_exact`."""
        self._roster: _Roster | None = None

    def reset(self) -> None:
        self.last_ball = [None] * len(self.last_ball)
        self.last_seen = [-math.inf] * len(self.last_seen)

    def sense_all(
        self,
        t: float,
        robots: Sequence[RobotTruth],
        ball: tuple[float, float],
        attacks_positive_x: dict[str, bool],
        referee: dict[str, RefereeView],
        *,
        battery: Sequence[float] | None = None,
    ) -> list[Sense]:
        """One `Sense` per robot (same order as ``robots``): `sense` with the truth as records."""
        return self.sense(
            t,
            [(r.team, r.number) for r in robots],
            [(r.x, r.y, r.angle) for r in robots],
            [r.has_ball for r in robots],
            ball,
            attacks_positive_x=attacks_positive_x,
            referee=referee,
            battery=battery,
        )

    def sense(
        self,
        t: float,
        ids: Sequence[tuple[str, int]],
        poses: Sequence[Sequence[float]],
        has_ball: Sequence[bool],
        ball: tuple[float, float],
        *,
        attacks_positive_x: dict[str, bool],
        referee: dict[str, RefereeView],
        battery: Sequence[float] | None = None,
    ) -> list[Sense]:
        """One `Sense` per robot, in the order of ``ids``.

        ``t`` is the match time (s); ``ids`` each robot's (team name, number); ``poses`` each
        robot's world (x m, y m, angle rad), e.g. ``pose.tolist()``; ``has_ball`` its IR
        sensors; ``ball`` the ball's world (x, y), m; ``attacks_positive_x`` and ``referee``
        per team name; ``battery`` each robot's charge, percent (default: full). The firmware
        reads its own pack, so the level is passed through without noise.
        """
        spec = self.spec
        roster = self._roster_for(ids)
        forwards = [attacks_positive_x[team] for team, _ in roster.ids]
        levels = [100.0] * len(poses) if battery is None else battery
        if self.exact:
            return self._sense_exact(t, roster, poses, has_ball, ball, forwards, attacks_positive_x, referee, levels)
        if self.everything_seen:
            ball_seen = [True] * len(poses)
            opponents_seen: list[tuple[int, ...]] = []
        else:
            ball_seen, opponents_seen = self._sight(roster, poses, has_ball, ball)
        draws = self._draws(len(poses), ball_seen, opponents_seen)
        estimates, mate_views = self._localise(roster, poses, has_ball, forwards, draws)
        in_full_view = self._in_full_view(roster, poses, attacks_positive_x) if self.everything_seen else {}
        # The ball as seen is worked out inline: this loop runs for every robot, every decision.
        ds, bs = spec.ball_distance_sigma, spec.ball_bearing_sigma_deg
        bx, by = ball
        senses = []
        for i, (x, y, angle) in enumerate(poses):
            team, number = roster.ids[i]
            forward = forwards[i]
            ex, ey, ea = estimates[i]
            if ball_seen[i]:
                dx, dy = bx - x, by - y
                distance = math.hypot(dx, dy) * (1.0 + (0.0 + ds * next(draws) if ds > 0 else 0.0))
                bearing = math.atan2(dy, dx) - angle + (math.radians(0.0 + bs * next(draws)) if bs > 0 else 0.0)
                bearing = (bearing + math.pi) % TAU - math.pi
                wx = ex + distance * math.cos(ea + bearing)
                wy = ey + distance * math.sin(ea + bearing)
                self.last_ball[i] = (wx, wy)
                self.last_seen[i] = t
                tx, ty = to_team_frame(wx, wy, forward)
                ball_view = new_ball_view(True, tx, ty, bearing, distance, 0.0)
            else:
                ball_view = self._remembered_ball(i, t, estimates[i], forward)
            if self.everything_seen:
                opponents = in_full_view[team]
            else:
                opponents = self._opponents(poses, opponents_seen[i], forward, draws)
            me = mate_views[i]
            mates = roster.mates[i](mate_views)
            box, level = referee[team], levels[i]
            senses.append(
                new_sense(t, number, me.x, me.y, me.heading, me.has_ball, ball_view, mates, opponents, box, level)
            )
        return senses

    # -- helpers of `sense` ---------------------------------------------------------------

    def _sense_exact(  # noqa: PLR0917 - `sense`'s arguments and what it derived from them
        self,
        t: float,
        roster: _Roster,
        poses: Sequence[Sequence[float]],
        has_ball: Sequence[bool],
        ball: tuple[float, float],
        forwards: Sequence[bool],
        attacks_positive_x: dict[str, bool],
        referee: dict[str, RefereeView],
        levels: Sequence[float],
    ) -> list[Sense]:
        """`sense` with ideal sight and no noise (`exact`): every robot sees the ball and every
        opponent, and every draw is 0. The arithmetic is `sense`'s with the zero terms dropped
        where that cannot change a bit: ``d · (1 + 0) = d``, and ``b + 0`` differs from ``b`` only
        for b = −0, which the bearing's wrap (``(b + π) % 2π − π``) turns into the same number."""
        mate_views = _exact_mate_views(roster, poses, has_ball, forwards)
        in_full_view = self._in_full_view(roster, poses, attacks_positive_x)
        bx, by = ball
        last_ball, last_seen = self.last_ball, self.last_seen
        ids, mates_of = roster.ids, roster.mates
        senses = []
        for i, ((x, y, angle), forward, me) in enumerate(zip(poses, forwards, mate_views, strict=True)):
            ex, ey, ea = x + 0.0, y + 0.0, angle + 0.0  # the self-localisation, as `_localise` has it
            dx, dy = bx - x, by - y
            distance = math.hypot(dx, dy)
            bearing = (math.atan2(dy, dx) - angle + math.pi) % TAU - math.pi
            wx = ex + distance * math.cos(ea + bearing)
            wy = ey + distance * math.sin(ea + bearing)
            last_ball[i] = (wx, wy)
            last_seen[i] = t
            tx, ty = to_team_frame(wx, wy, forward)
            ball_view = new_ball_view(True, tx, ty, bearing, distance, 0.0)
            team, number = ids[i]
            mates, opponents, box = mates_of[i](mate_views), in_full_view[team], referee[team]
            senses.append(
                new_sense(t, number, me.x, me.y, me.heading, me.has_ball, ball_view, mates, opponents, box, levels[i])
            )
        return senses

    def _roster_for(self, ids: Sequence[tuple[str, int]]) -> _Roster:
        """The `_Roster` of ``ids``, rebuilt only when the robots change."""
        roster = self._roster
        if roster is None or (roster.ids is not ids and roster.ids != tuple(ids)):
            roster = self._roster = _Roster.of(ids)
        return roster

    def _draws(self, n: int, ball_seen: Sequence[bool], opponents_seen: Sequence[Sequence[int]]) -> Iterator[float]:
        """This decision's standard normal draws, in the order `sense` uses them, taken at once.

        ``rng.standard_normal(k)`` yields the same numbers as k calls of ``rng.normal(0, 1)``, and
        ``0.0 + σ·z`` is exactly what ``rng.normal(0, σ)`` returns for that draw z.
        """
        per_robot, per_ball, per_opponent = self._draws_per
        count = n * per_robot
        if per_ball:
            count += per_ball * sum(ball_seen)
        if per_opponent:
            count += per_opponent * sum(map(len, opponents_seen))
        return iter(self.rng.standard_normal(count).tolist() if count else ())

    def _localise(
        self,
        roster: _Roster,
        poses: Sequence[Sequence[float]],
        has_ball: Sequence[bool],
        forwards: Sequence[bool],
        draws: Iterator[float],
    ) -> tuple[list[tuple[float, float, float]], list[MateView]]:
        """Each robot's self-localisation and compass: world (x m, y m, angle rad), and as its
        `MateView` in its team's frame (what it shares, and its own position in its `Sense`)."""
        ps, cs = self.spec.position_sigma, self.spec.compass_sigma_deg
        estimates = []
        views = []
        for (_, number), (x, y, angle), holds, forward in zip(roster.ids, poses, has_ball, forwards, strict=True):
            ex = x + (0.0 + ps * next(draws) if ps > 0 else 0.0)
            ey = y + (0.0 + ps * next(draws) if ps > 0 else 0.0)
            ea = angle + (math.radians(0.0 + cs * next(draws)) if cs > 0 else 0.0)
            estimates.append((ex, ey, ea))
            tx, ty, ta = pose_to_team_frame(ex, ey, ea, forward)
            views.append(new_mate_view(number, tx, ty, ta, holds))
        return estimates, views

    def _in_full_view(
        self, roster: _Roster, poses: Sequence[Sequence[float]], attacks_positive_x: dict[str, bool]
    ) -> dict[str, tuple[OpponentView, ...]]:
        """With ideal sight, per team: every opponent, exact, in the team's frame (the same for
        every robot of the team)."""
        views = {}
        for team, forward in attacks_positive_x.items():
            others = roster.rivals[team](poses) if team in roster.rivals else ()
            views[team] = tuple([new_opponent_view(px, py) for px, py in points_to_team_frame(others, forward)])
        return views

    def _sight(
        self, roster: _Roster, poses: Sequence[Sequence[float]], has_ball: Sequence[bool], ball: tuple[float, float]
    ) -> tuple[list[bool], list[tuple[int, ...]]]:
        """Per robot: whether it sees the ball (or holds it), and which opponents it sees."""
        bx, by = ball
        ball_seen = []
        opponents_seen = []
        for i, (vx, vy, angle) in enumerate(poses):
            offsets = [(px - vx, py - vy) for px, py, _ in poses]
            opponents = roster.opponents[i]
            # Targets as (world offset from the viewer, robot not to count as an obstacle).
            targets = [(*offsets[j], j) for j in opponents]
            if not has_ball[i]:
                targets.append((bx - vx, by - vy, i))
            visible = self._visible(angle, offsets, targets, viewer=i)
            ball_seen.append(has_ball[i] or visible[-1])
            opponents_seen.append(tuple([j for j, seen in zip(opponents, visible, strict=False) if seen]))
        return ball_seen, opponents_seen

    def _visible(
        self,
        angle: float,
        offsets: Sequence[tuple[float, float]],
        targets: Sequence[tuple[float, float, int]],
        *,
        viewer: int,
    ) -> list[bool]:
        """Whether robot ``viewer``, facing ``angle`` (world rad), sees each target: within range
        and field of regard, and not hidden behind a robot. A target is its world offset from the
        viewer (dx, dy), m, and the robot it is (or the viewer); ``offsets`` are every robot's
        world offset from the viewer, m."""
        spec = self.spec
        limited = spec.field_of_regard_deg < 360.0
        half_field = spec.field_of_regard_deg / 2
        radius = self.robot_radius
        visible = []
        for dx, dy, target in targets:
            distance = math.hypot(dx, dy)
            if distance > spec.range:
                visible.append(False)
                continue
            if limited:
                off = abs(wrap_angle(math.atan2(dy, dx) - angle))
                if math.degrees(off) > half_field:
                    visible.append(False)
                    continue
            if spec.occlusion and distance > 0:
                ux, uy = dx / distance, dy / distance
                reach = distance - radius
                for k, (qx, qy) in enumerate(offsets):
                    along = qx * ux + qy * uy  # robot k's distance along the line of sight, m
                    if 0.0 < along < reach and abs(-qx * uy + qy * ux) < radius and k not in (viewer, target):
                        visible.append(False)  # robot k stands in the way
                        break
                else:
                    visible.append(True)
                continue
            visible.append(True)
        return visible

    def _remembered_ball(
        self, i: int, t: float, estimate: tuple[float, float, float], forward: bool
    ) -> BallView:
        """Robot ``i``'s `BallView` of a ball it does not see: the last place it saw it, from its
        self-``estimate`` (world x m, y m, angle rad); zeros if it never saw it."""
        last = self.last_ball[i]
        if last is None:
            return new_ball_view(False, 0.0, 0.0, 0.0, 0.0, math.inf)
        ex, ey, ea = estimate
        dx, dy = last[0] - ex, last[1] - ey
        bearing = wrap_angle(math.atan2(dy, dx) - ea)
        bx, by = to_team_frame(last[0], last[1], forward)
        return new_ball_view(False, bx, by, bearing, math.hypot(dx, dy), t - self.last_seen[i])

    def _opponents(
        self, poses: Sequence[Sequence[float]], seen: Sequence[int], forward: bool, draws: Iterator[float]
    ) -> tuple[OpponentView, ...]:
        """The opponents ``seen`` (robot indices), each with its own position noise, team frame."""
        sigma = self.spec.opponent_sigma
        views = []
        for j in seen:
            x, y, _ = poses[j]
            ox = x + (0.0 + sigma * next(draws) if sigma > 0 else 0.0)
            oy = y + (0.0 + sigma * next(draws) if sigma > 0 else 0.0)
            px, py = to_team_frame(ox, oy, forward)
            views.append(new_opponent_view(px, py))
        return tuple(views)
