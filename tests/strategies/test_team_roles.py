"""The `team` roles in scripted scenes: the goalkeeper saves shots, a pass is received, set plays
keep their distance, and the lineup numbers the roles.

Scenes are real matches (`scene_kit.SceneRun`: physics, perception noise, referee) started in
play; the numbers asserted are measured over the trials listed and fixed by the seeds.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scene_kit import SceneRun, far_corner, seat_point

from robosoccer.command import Command
from robosoccer.game import Team
from robosoccer.match_config import load_match
from robosoccer.sense import MatchInfo, Sense
from strategies.team import Attacker, Defender, Goalkeeper, TeamPlay, goalkeeper, role_name
from strategies.team.kit import BallTracker, guard_pushing, pass_power

CYAN, MAGENTA = Team.CYAN, Team.MAGENTA
SHOT_TRIALS = 40
"""Shots from 6 m in the save test (and in its control without a keeper)."""


def _shot(seed: int, aim_y: float, bearing: float, keeper: bool) -> bool:
    """Whether a full-power shot from 6 m (from ``bearing`` rad off the goal's axis, aimed at
    ``aim_y`` on magenta's goal line) goes in, with magenta's goalkeeper on its line or parked."""
    config = load_match("5v5")
    half = config.pitch_spec().length / 2
    sx, sy = half - 6.0 * math.cos(bearing), 6.0 * math.sin(bearing)
    angle = math.atan2(aim_y - sy, half - sx)
    poses = {(CYAN, 0): (sx, sy, angle)}
    # the keeper stands where it has been tracking the ball to (magenta's team frame is the
    # world turned half round: its goal at -x)
    tx, ty = goalkeeper.guard_point(-sx, -sy, half, config.pitch_spec().goal_width)
    poses[(MAGENTA, 0)] = (-tx, -ty, math.pi) if keeper else far_corner(config, 0)
    for k in range(1, 5):
        poses[(CYAN, k)] = far_corner(config, k)
        poses[(MAGENTA, k)] = (far_corner(config, k)[0], -far_corner(config, k)[1], 0.0)

    def shooter(sense: Sense, k: int) -> Command:
        return Command(0, handler=k < 5, kick=1.0 if k == 5 else 0.0)

    run = SceneRun(
        config, seed, seat_point(config, sx, sy, angle), poses, {(MAGENTA, 0): Goalkeeper}, {(CYAN, 0): shooter}
    )
    for _ in range(150):  # 3 s at 50 Hz: an 8 m/s shot crosses 6 m in under 1 s
        kinds = run.step()
        if "goal" in kinds or "goal_disallowed" in kinds:
            return True
        if "ball_out" in kinds:
            return False
    return False


def _shots(keeper: bool) -> list[bool]:
    rng = np.random.default_rng(12)
    inner = load_match("5v5").pitch_spec().goal_width / 2 - 0.2  # on target: inside the posts
    return [
        _shot(trial, float(rng.uniform(-inner, inner)), float(rng.uniform(-0.5, 0.5)), keeper)
        for trial in range(SHOT_TRIALS)
    ]


def test_the_shots_are_on_target_without_a_keeper() -> None:
    """The control: the same 40 shots with the keeper parked go in (measured: 40 of 40), so a
    save is a save."""
    assert sum(_shots(keeper=False)) >= SHOT_TRIALS - 1


def test_the_goalkeeper_saves_at_least_60_percent_of_shots_from_6_m() -> None:
    """40 full-power shots (8 m/s) from 6 m, aimed uniformly inside the posts from up to ±29°
    off the axis: the keeper saves 60 % or more (measured: 26 of 40, 65 %). The robot's
    acceleration limit (200 rpm/s at the wheels) lets it move only ~0.15 m while a shot
    travels, so the keeper's positioning, not its reaction, makes the saves."""
    goals = sum(_shots(keeper=True))
    saves = SHOT_TRIALS - goals
    assert saves / SHOT_TRIALS >= 0.6, f"saved {saves} of {SHOT_TRIALS}"


@pytest.mark.parametrize("seed", range(4))
def test_a_pass_of_3_m_is_received(seed: int) -> None:
    """3v3: the defender holding the ball at the half-way line passes to the attacker waiting at
    its spot 3 m away (open lane, opponents parked); the attacker has it within 4 s."""
    config = load_match("3v3")
    receiver = (CYAN, 2)
    poses = {(CYAN, 0): (-5.5, 0.0, 0.0), (CYAN, 1): (-1.5, 0.0, 0.0), receiver: (1.3, 1.6, math.pi)}
    for k in range(3):
        poses[(MAGENTA, k)] = (far_corner(config, k)[0] + 6.0, far_corner(config, k)[1], math.pi)
    ball = seat_point(config, -1.5, 0.0, 0.0)
    assert math.hypot(1.3 - ball[0], 1.6 - ball[1]) == pytest.approx(3.0, abs=0.1)
    roles = {(CYAN, 0): Goalkeeper, (CYAN, 1): Defender, receiver: Attacker}
    run = SceneRun(config, seed, ball, poses, roles)
    kicked = None
    for k in range(300):
        run.step()
        if kicked is None and run.match.applied[run.keys.index((CYAN, 1))].kick > 0:
            kicked = k
        if kicked is not None and run.sense_of(receiver).has_ball:
            assert (k - kicked) / config.rates.decision_hz < 4.0
            return
    pytest.fail(f"the pass was not received (kicked at decision {kicked})")


def test_pass_power_grows_with_distance_and_stays_in_range() -> None:
    powers = [pass_power(d) for d in (0.0, 1.0, 3.0, 6.0, 10.0, 100.0)]
    assert powers == sorted(powers)
    assert all(0.0 < p <= 1.0 for p in powers)


def test_the_pushing_guard_slows_a_robot_driving_into_a_touching_opponent() -> None:
    """A robot facing +x with an opponent touching in front: state 3 at 200 rpm is cut to the
    guard's speed; the same command away from the opponent is left alone."""
    from robosoccer.sense import BallView, OpponentView, RefereeView

    info = _info()
    referee = RefereeView("play", 0, 0, 10.0, 1, None, None, False)
    ball = BallView(True, 2.0, 0.0, 0.0, 2.0)
    touching = Sense(1.0, 1, 0.0, 0.0, 0.0, False, ball, (), (OpponentView(0.55, 0.0),), referee)
    fast = Command(3, 0.0, 200.0, handler=True)
    assert guard_pushing(fast, touching, info).speed_rpm < 30.0
    behind = Sense(1.0, 1, 0.0, 0.0, 0.0, False, ball, (), (OpponentView(-0.55, 0.0),), referee)
    assert guard_pushing(fast, behind, info) == fast


def test_the_ball_tracker_estimates_a_rolling_balls_velocity() -> None:
    from robosoccer.sense import BallView, RefereeView

    referee = RefereeView("play", 0, 0, 10.0, 1, None, None, False)
    tracker = BallTracker()
    for k in range(10):
        t = 0.02 * k
        ball = BallView(True, 3.0 - 2.0 * t, 0.5 * t, 0.0, 3.0)
        path = tracker.update(Sense(t, 0, -8.0, 0.0, 0.0, False, ball, (), (), referee))
    assert path is not None
    assert path.vx == pytest.approx(-2.0, abs=0.05) and path.vy == pytest.approx(0.5, abs=0.05)
    assert path.crossing_y(-8.55) == pytest.approx(path.y + path.vy * (-8.55 - path.x) / path.vx, abs=1e-9)
    assert path.crossing_y(5.0) is None  # moving away from that line


def test_the_opponents_restart_keeps_every_robot_clear_of_the_ball() -> None:
    """A free kick for magenta at the centre: every cyan robot of `team` ends ≥ 3 m from the ball."""
    from robosoccer.game import GameState, PlayMode
    from robosoccer.match import Match
    from robosoccer.scene import FixedScene, Scene

    config = load_match("5v5")
    poses = {(CYAN, k): (0.4 * (k - 2), 0.3 * k, 0.0) for k in range(5)}
    poses.update({(MAGENTA, k): (4.0 + 0.6 * k, -3.0, math.pi) for k in range(5)})
    poses[(CYAN, 0)] = (-8.5, 0.0, 0.0)
    state = GameState(mode=PlayMode.FREE_KICK, next_mode=None, restart_team=MAGENTA, restart_spot=(0.0, 0.0))
    match = Match(config, 0, FixedScene(Scene.of((0.0, 0.0), poses, state)))
    players = [TeamPlay() for _ in range(5)]
    for k, player in enumerate(players):
        player.reset(match.info(match.robots[k]), match.strategy_rng(k))
    for _ in range(150):
        senses = match.observe()
        if senses[0].referee.restart != "opponent":
            break
        match.apply([p.decide(s) for p, s in zip(players, senses[:5], strict=True)] + [Command(0)] * 5)
    gaps = [math.hypot(*(match.sim.pose[k, :2] - match.sim.ball_position[0])) for k in range(5)]
    assert min(gaps) >= 3.0, gaps


def test_the_lineup() -> None:
    assert [role_name(n, 1) for n in range(1)] == ["attacker"]
    assert [role_name(n, 3) for n in range(3)] == ["goalkeeper", "attacker", "attacker"]
    assert [role_name(n, 4) for n in range(4)] == ["goalkeeper", "defender", "attacker", "attacker"]
    assert [role_name(n, 5) for n in range(5)] == ["goalkeeper", "defender", "defender", "attacker", "attacker"]
    assert TeamPlay.role_for(0, 5) is Goalkeeper


def _info() -> MatchInfo:
    from robosoccer.match import Match

    match = Match(load_match("3v3"), 0)
    return match.info(match.robots[1])
