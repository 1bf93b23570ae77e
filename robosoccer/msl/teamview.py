"""A team's MSL worldstate of a simulated moment: what its base station would report.

Frame: the team's own frame (`robosoccer.game.frame`): origin at the centre spot, +x toward the
goal the team attacks, +y to the left of that, headings CCW from +x, rad; m and m/s. A team that
attacks −x in this half sees world values turned by π. (Real teams choose their own frame;
`robosoccer.msl.transform` maps either axis convention back.)

Contents (the schema's fields, `robosoccer.msl.worldstate`): every robot of the team with ``id``
= number + 1 (MSL numbers robots from 1; our goalkeeper is number 0), ``pose``, ``velocity``
[vx, vy, ω], ``ballEngaged`` (the handler's IR sensors), ``intention`` when the strategy has
one; the ball with confidence 1; the opponents as ``obstacles`` (radius = footprint radius,
confidence 1). These are the simulator's true values, not a perception: the export shows what
happened, not what a robot believed. ``batteryLevel`` is each robot's simulated charge in
percent (`robosoccer.physics.battery`, one decimal), when the caller passes it (left out
otherwise: a made-up level would be misread as measured). ``targetPose`` is left out: the
strategies send motion commands, not targets.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from robosoccer.game.frame import angle_to_team_frame, to_team_frame


def _r(value: float) -> float:
    """Millimetre resolution, as real stations write (keeps the logs small)."""
    return round(float(value), 4)


def team_worldstate(
    team: str,
    team_name: str,
    *,
    robots: Sequence[tuple[str, int]],
    pose: Sequence[Sequence[float]],
    velocity: Sequence[Sequence[float]],
    engaged: Sequence[bool],
    ball: tuple[float, float, float, float],
    attacks_positive_x: bool,
    robot_radius: float,
    intentions: Mapping[tuple[str, int], str] | None = None,
    team_intention: str = "",
    battery: Sequence[float] | None = None,
) -> dict[str, Any]:
    """The worldstate of ``team`` (see the module docstring). ``robots`` is (team, number) per
    row of ``pose`` (world x, y, θ), ``velocity`` (world vx, vy, ω) and ``engaged``; ``ball`` is
    world (x, y, vx, vy)."""
    forward = attacks_positive_x
    own: list[dict[str, Any]] = []
    obstacles: list[dict[str, Any]] = []
    for index, (colour, number) in enumerate(robots):
        x, y = to_team_frame(pose[index][0], pose[index][1], forward)
        vx, vy = to_team_frame(velocity[index][0], velocity[index][1], forward)
        if colour != team:
            obstacles.append(
                {"position": [_r(x), _r(y)], "velocity": [_r(vx), _r(vy)], "radius": robot_radius, "confidence": 1.0}
            )
            continue
        robot: dict[str, Any] = {
            "id": number + 1,
            "pose": [_r(x), _r(y), _r(angle_to_team_frame(pose[index][2], forward))],
            "velocity": [_r(vx), _r(vy), _r(velocity[index][2])],
            "ballEngaged": 1 if engaged[index] else 0,
        }
        if battery is not None:
            robot["batteryLevel"] = round(float(battery[index]), 1)
        if intentions and (colour, number) in intentions:
            robot["intention"] = intentions[(colour, number)]
        own.append(robot)
    bx, by = to_team_frame(ball[0], ball[1], forward)
    bvx, bvy = to_team_frame(ball[2], ball[3], forward)
    return {
        "type": "worldstate",
        "teamName": team_name,
        "intention": team_intention,
        "robots": own,
        "balls": [{"position": [_r(bx), _r(by), 0.0], "velocity": [_r(bvx), _r(bvy), 0.0], "confidence": 1.0}],
        "obstacles": obstacles,
        "ageMs": 0,
    }
