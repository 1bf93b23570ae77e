"""`StateLayout` and `TeamStateLayout`: the global state for centralised critics, one flat float32 vector.

Ground truth in the **world frame** (x along the pitch, origin at the centre spot; cyan attacks
+x in the first half and −x in the second: see ``referee.second_half``), from the simulation
and the referee rather than any robot's senses. Positions are divided by half the pitch length,
velocities by `SPEED_SCALE` / `SPIN_SCALE`; every value is clipped into its bounds. In order:

    ball        x, y, vx, vy
    <robot>     x, y, cos_angle, sin_angle, vx, vy, spin, has_ball      for cyan_0 … magenta_{N−1}
    referee     mode.<m> (one-hot), restart_cyan, restart_magenta, has_restart_spot,
                restart_spot_x, restart_spot_y, stopped, score_difference (cyan − magenta),
                clock, second_half

`TeamStateLayout` is the same ground truth in one team's frame (the env's ``state_frame``): the
team attacks +x whatever the half, its robots come first (``own_0`` … ``own_{N−1}``, then
``opponent_0`` …), and the referee block says own/opponent instead of cyan/magenta, as the
observations do — so one critic serves both sides of a self-play match.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from robosoccer.env.observation import (
    MODE_INDEX,
    MODES,
    SCORE_CAP,
    Field,
    FieldTable,
    direction_fields,
    flag,
    mode_fields,
    position_fields,
)
from robosoccer.game import Team, attack_direction
from robosoccer.match import Match

SPEED_SCALE = 10.0
"""Velocities are divided by this, m/s (a kicked ball reaches about 8 m/s)."""
SPIN_SCALE = 20.0
"""Angular velocities are divided by this, rad/s."""
VELOCITY_BOUND = 2.0


def _velocity(prefix: str, what: str) -> list[Field]:
    return [
        Field(f"{prefix}vx", -VELOCITY_BOUND, VELOCITY_BOUND, f"x velocity of {what}, m/s ÷ {SPEED_SCALE:g}"),
        Field(f"{prefix}vy", -VELOCITY_BOUND, VELOCITY_BOUND, f"y velocity of {what}, m/s ÷ {SPEED_SCALE:g}"),
    ]


class StateLayout(FieldTable):
    """The global state of a match of ``robots`` (agent names, `Match.robots` order)."""

    what = "state"

    def __init__(self, robots: list[str], pitch_length: float, half_duration: float) -> None:
        self.scale = 2.0 / pitch_length
        self.half_duration = half_duration
        fields: list[Field] = [*position_fields("ball.", "the ball, world frame"), *_velocity("ball.", "the ball")]
        for name in robots:
            fields += [
                *position_fields(f"{name}.", f"{name}, world frame"),
                *direction_fields(f"{name}.", "angle", f"{name}'s facing, world frame"),
                *_velocity(f"{name}.", name),
                Field(f"{name}.spin", -VELOCITY_BOUND, VELOCITY_BOUND,
                      f"angular velocity of {name}, rad/s ÷ {SPIN_SCALE:g} (CCW +)"),
                flag(f"{name}.has_ball", f"{name}'s IR sensors see the ball"),
            ]
        fields += [
            *mode_fields("referee."),
            flag("referee.restart_cyan", "cyan takes the pending or current restart"),
            flag("referee.restart_magenta", "magenta takes it"),
            flag("referee.has_restart_spot", "a restart spot is set"),
            *position_fields("referee.restart_spot_", "the restart spot, world frame (0 if none)"),
            flag("referee.stopped", "robots are held in state 0"),
            Field("referee.score_difference", -1.0, 1.0, f"(cyan − magenta goals) ÷ {SCORE_CAP}, clipped"),
            Field("referee.clock", 0.0, 1.0, "seconds played in this half ÷ half_duration, clipped"),
            flag("referee.second_half", "the second half is being played (cyan attacks −x)"),
        ]
        self._define(fields)

    def encode(self, match: Match) -> NDArray[np.float32]:
        """The state of ``match`` now (a new array)."""
        s = self.scale
        sim = match.sim
        v = SPEED_SCALE
        ball, ball_v = sim.ball_position[0], sim.ball_velocity[0]
        values = [ball[0] * s, ball[1] * s, ball_v[0] / v, ball_v[1] / v]
        for i in range(len(match.robots)):
            x, y, angle = sim.pose[i]
            vx, vy, spin = sim.velocity[i]
            values += [x * s, y * s, math.cos(angle), math.sin(angle), vx / v, vy / v, spin / SPIN_SCALE,
                       float(sim.ir[i])]
        state = match.state
        mode = [0.0] * len(MODES)
        mode[MODE_INDEX[state.mode.value]] = 1.0
        values += mode
        spot = state.restart_spot
        values += [
            float(state.restart_team is Team.CYAN),
            float(state.restart_team is Team.MAGENTA),
            float(spot is not None),
            spot[0] * s if spot is not None else 0.0,
            spot[1] * s if spot is not None else 0.0,
            float(match.referee.stopped),
            (state.score[0] - state.score[1]) / SCORE_CAP,
            state.clock / self.half_duration,
            float(state.half == 2),
        ]
        out = np.array(values, dtype=np.float32)
        return np.clip(out, self.low, self.high, out=out)


STATE_FRAMES = ("world", "cyan", "magenta")
"""The env's ``state_frame`` values: the world frame, or a team's."""


class TeamStateLayout(FieldTable):
    """The global state of a match of ``team_size`` a side, in ``team``'s frame."""

    what = "state"

    def __init__(self, team: Team, team_size: int, pitch_length: float, half_duration: float) -> None:
        self.team = team
        self.team_size = team_size
        self.scale = 2.0 / pitch_length
        self.half_duration = half_duration
        frame = f"{team.value}'s frame"
        fields: list[Field] = [*position_fields("ball.", f"the ball, {frame}"), *_velocity("ball.", "the ball")]
        for side in ("own", "opponent"):
            for n in range(team_size):
                name = f"{side}_{n}"
                fields += [
                    *position_fields(f"{name}.", f"{side} robot {n}, {frame}"),
                    *direction_fields(f"{name}.", "angle", f"{side} robot {n}'s facing, {frame}"),
                    *_velocity(f"{name}.", f"{side} robot {n}, {frame}"),
                    Field(f"{name}.spin", -VELOCITY_BOUND, VELOCITY_BOUND,
                          f"angular velocity of {side} robot {n}, rad/s ÷ {SPIN_SCALE:g} (CCW +)"),
                    flag(f"{name}.has_ball", f"{side} robot {n}'s IR sensors see the ball"),
                ]
        fields += [
            *mode_fields("referee."),
            flag("referee.restart_own", "our team takes the pending or current restart"),
            flag("referee.restart_opponent", "the opponents take it"),
            flag("referee.has_restart_spot", "a restart spot is set"),
            *position_fields("referee.restart_spot_", f"the restart spot, {frame} (0 if none)"),
            flag("referee.stopped", "robots are held in state 0"),
            Field("referee.score_difference", -1.0, 1.0, f"(own − opponent goals) ÷ {SCORE_CAP}, clipped"),
            Field("referee.clock", 0.0, 1.0, "seconds played in this half ÷ half_duration, clipped"),
            flag("referee.second_half", "the second half is being played"),
        ]
        self._define(fields)

    def encode(self, match: Match) -> NDArray[np.float32]:
        """The state of ``match`` now in the team's frame (a new array)."""
        state = match.state
        turn = 1.0 if attack_direction(self.team, state.half) > 0 else -1.0
        """+1: the team frame is the world frame; −1: turned by π."""
        s = self.scale * turn
        sim = match.sim
        v = SPEED_SCALE / turn
        ball, ball_v = sim.ball_position[0], sim.ball_velocity[0]
        values = [ball[0] * s, ball[1] * s, ball_v[0] / v, ball_v[1] / v]
        order = sorted(range(len(match.robots)), key=lambda i: (match.robots[i].team is not self.team, i))
        for i in order:
            x, y, angle = sim.pose[i]
            vx, vy, spin = sim.velocity[i]
            values += [x * s, y * s, turn * math.cos(angle), turn * math.sin(angle), vx / v, vy / v,
                       spin / SPIN_SCALE, float(sim.ir[i])]
        mode = [0.0] * len(MODES)
        mode[MODE_INDEX[state.mode.value]] = 1.0
        values += mode
        spot = state.restart_spot
        own, opponent = state.score if self.team is Team.CYAN else state.score[::-1]
        values += [
            float(state.restart_team is self.team),
            float(state.restart_team is not None and state.restart_team is not self.team),
            float(spot is not None),
            spot[0] * s if spot is not None else 0.0,
            spot[1] * s if spot is not None else 0.0,
            float(match.referee.stopped),
            (own - opponent) / SCORE_CAP,
            state.clock / self.half_duration,
            float(state.half == 2),
        ]
        out = np.array(values, dtype=np.float32)
        return np.clip(out, self.low, self.high, out=out)
