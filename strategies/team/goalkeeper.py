"""`Goalkeeper`: narrows the angle on the line from its goal centre to the ball, and steps into shots.

A full-power shot (8 m/s) from 4 m is in the net in half a second, while the robot's
acceleration limit lets it move ~0.15 m: the keeper's position, not its reaction, makes a save.
So it stands on the line from the goal centre to the ball (`guard_point`), as far out as a real
keeper comes to narrow the angle: `NARROW` of the ball's distance, at least `LINE` and at most
`OUT_MAX` out (inside its penalty area), clamped to the goal mouth. Its body (0.51 m, plus the
ball's width) then hides a larger part of the goal from the ball: from 4 m straight on, 0.8 m
out it covers 45 % of the 2 m goal, 1.6 m out 61 %.

The ball's velocity comes from `kit.BallTracker`. A ball rolling toward the goal line faster
than `SHOT_SPEED` is a shot: the keeper moves (state 1, facing kept) to where the ball's path
crosses its own x, clamped to the goal mouth. A slow ball in or just round the penalty area
near the keeper is cleared (caught and passed out to a team-mate, or played wide): the outfield
leaves that zone to it. A keeper that ends up behind its goal line goes round the post first.
"""

from __future__ import annotations

import math

from robosoccer.command import Command
from robosoccer.sense import Sense
from strategies.base import chase, go_to, turn_to
from strategies.team.kit import BallPath, distance, pass_power
from strategies.team.role import Role

LINE = 0.8
"""Least distance of the keeper from its goal centre, m."""
NARROW = 0.4
"""How far out the keeper comes, as a fraction of the ball's distance from the goal centre."""
OUT_MAX = 1.7
"""Most distance of the keeper from its goal centre, m, and never so far that its body leaves
the penalty area (less a 0.1 m margin): 1.7 m in MSL's 2.25 m area, 1.15 m in the minimum
field's 1.5 m one."""
SHOT_SPEED = 0.8
"""A ball faster than this toward the goal line is a shot to block, m/s."""
CLEAR_REACH = 2.0
"""The keeper goes for a slow ball in its penalty area this near, m."""


def guard_point(
    bx: float, by: float, half_length: float, goal_width: float, out_max: float = OUT_MAX
) -> tuple[float, float]:
    """Where the keeper stands for a ball at (``bx``, ``by``), team frame m (its goal at x =
    −``half_length``): on the line from the goal centre to the ball, `NARROW` of the ball's
    distance out (between `LINE` and ``out_max``), y clamped to the goal mouth less 0.2 m, x at
    least 0.5 m out."""
    gx = -half_length
    dx, dy = bx - gx, by
    reach = max(1e-6, math.hypot(dx, dy))
    out = min(out_max, max(LINE, NARROW * reach))
    half = goal_width / 2 - 0.2
    x = max(gx + 0.5, gx + out * dx / reach)
    y = max(-half, min(half, out * dy / reach))
    return x, y


class Goalkeeper(Role):
    """Blocks shots from the ball's path; shadows the ball otherwise; clears slow balls."""

    def spot(self, sense: Sense) -> tuple[float, float]:
        info = self.info
        return guard_point(sense.ball.x, sense.ball.y, info.pitch_length / 2, info.goal_width, self.out_max())

    def out_max(self) -> float:
        """How far out this pitch lets the keeper come (`OUT_MAX`, inside the penalty area), m."""
        info = self.info
        return max(LINE, min(OUT_MAX, info.penalty_area_depth - info.robot_radius - 0.1))

    def clamp_mouth(self, y: float) -> float:
        half = self.info.goal_width / 2 - 0.2
        return max(-half, min(half, y))

    def block_y(self, sense: Sense, path: BallPath | None) -> float | None:
        """Where a shot's path crosses the keeper's x (None: no shot coming)."""
        if path is None or path.vx > -SHOT_SPEED:
            return None
        crossing = path.crossing_y(sense.x)
        if crossing is None or abs(crossing) > self.info.goal_width / 2 + 0.6:
            return None
        return self.clamp_mouth(crossing)

    def round_the_post(self, sense: Sense) -> tuple[float, float] | None:
        """Behind its goal line (pushed there, or after a clearance): the point beside the post
        to go to first, so it does not drive into the back of its own net; else None."""
        info = self.info
        goal_x = -info.pitch_length / 2
        if sense.x > goal_x + 0.1:
            return None
        side = 1.0 if sense.y >= 0 else -1.0
        return goal_x + 0.6, side * (info.goal_width / 2 + info.robot_radius + 0.4)

    def without_ball(self, sense: Sense, path: BallPath | None) -> Command:
        info = self.info
        ball = sense.ball
        detour = self.round_the_post(sense)
        if detour is not None:
            return go_to(sense, info, *detour, top_speed=2.0)
        block = self.block_y(sense, path)
        if block is not None:
            return go_to(sense, info, sense.x, block, top_speed=3.0, gain=6.0)
        slow = path is None or path.speed < 1.0
        in_front = ball.x > sense.x + 0.15  # never drive a ball that is behind it toward the goal
        # the outfield leaves the area and a margin round it (`Role.area_reach`) to the keeper
        mine = self.in_own_area(ball.x, ball.y, margin=self.area_reach() + 0.1)
        if slow and in_front and mine and ball.distance < CLEAR_REACH:
            return chase(sense, info, speed_rpm=180.0)
        x, y = self.spot(sense)
        if math.hypot(x - sense.x, y - sense.y) < 0.1 and abs(ball.bearing) > 0.4:
            return turn_to(ball.bearing)
        return go_to(sense, info, x, y, top_speed=2.5, gain=4.0)

    def opponent_restart(self, sense: Sense) -> Command:
        x, y = self.spot(sense)
        if math.hypot(x - sense.x, y - sense.y) > 0.1:
            return go_to(sense, self.info, x, y, top_speed=2.0)
        return self.face_ball(sense)

    def with_ball(self, sense: Sense) -> Command:
        target = self.pass_target(sense)
        if target is None:
            side = 1.0 if sense.y >= 0 else -1.0
            target = (sense.x + 4.0, side * (self.info.pitch_width / 2 - 1.5))
        return self.aimer.step(sense, target, power=pass_power(distance((sense.x, sense.y), target)), tolerance=0.25)
