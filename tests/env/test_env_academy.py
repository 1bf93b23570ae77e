"""The academy scenarios (matches/academy/): PettingZoo's suite on each, their seeded starts,
and their early ends (goal, ball out, any stoppage, time limit)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from env_testkit import in_play, quick_module
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, parallel_seed_test, render_test, seed_test
from pettingzoo.utils.conversions import parallel_to_aec

from robosoccer.env import env, parallel_env
from robosoccer.game import Team
from robosoccer.match import Match
from robosoccer.match_config import MATCHES_DIR, load_match
from robosoccer.scenario import span_of
from robosoccer.scene import Scene

SCENARIOS = sorted(f"academy/{p.stem}" for p in (MATCHES_DIR / "academy").glob("*.toml"))
STAND = np.array([-1.0, 0.0, -1.0, -1.0, -1.0], dtype=np.float32)
"""Box action: state 0, handler off, no kick."""

pytestmark = pytest.mark.filterwarnings("ignore:render_mode='human' shows no window:RuntimeWarning")


def test_the_issue_s_six_scenarios_are_there() -> None:
    assert [f"academy/{n}" for n in sorted(
        ["empty_goal", "run_to_score", "pass_and_shoot", "3_vs_1_keeper", "corner", "dribble_backward"])] == SCENARIOS


@pytest.mark.parametrize("name", SCENARIOS)
def test_pettingzoo_suite(name: str) -> None:
    args = {"match": name, "action_format": "box"}
    parallel_api_test(parallel_env(**args), num_cycles=200)
    api_test(env(**args), num_cycles=200)
    seed_test(functools.partial(env, **args), num_cycles=200)
    parallel_seed_test(functools.partial(parallel_env, **args), num_cycles=200)
    seed_test(lambda: parallel_to_aec(parallel_env(**args)), num_cycles=200)
    max_cycles_test(quick_module(**args))
    render_test(functools.partial(env, **args))


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_start_is_drawn_from_the_seed_within_the_file_s_ranges(name: str) -> None:
    config = load_match(name)
    spec = config.scenario
    starts = []
    for seed in (0, 1, 0):
        match = Match(config, seed)
        poses = {r.key(): tuple(match.sim.pose[i].tolist()) for i, r in enumerate(match.robots)}
        ball = tuple(match.sim.ball_position[0].tolist())
        starts.append((poses, ball))
        assert match.state.mode.value == "play"
        for start in spec.robots:
            x, y, _ = poses[start.robot]
            dx, dy = (ball if start.relative_to == "ball" else (0.0, 0.0))
            assert span_of(start.x)[0] - 1e-9 <= x - dx <= span_of(start.x)[1] + 1e-9
            assert span_of(start.y)[0] - 1e-9 <= y - dy <= span_of(start.y)[1] + 1e-9
        if spec.ball.held_by:
            x, y, angle = poses[spec.ball.held_by]
            seat = config.robot.seat_x(config.ball.radius)
            assert ball == pytest.approx((x + seat * math.cos(angle), y + seat * math.sin(angle)))
    assert starts[0] == starts[2]
    assert starts[0] != starts[1]


def test_a_held_ball_is_held_once_the_handler_runs() -> None:
    e = parallel_env(match="academy/run_to_score", action_format="box")
    e.reset(seed=3)
    hold = np.array([-1.0, 0.0, -1.0, 1.0, -1.0], dtype=np.float32)
    for _ in range(3):
        e.step({"cyan_0": hold})
    assert e.match.sim.ir[0]


def test_parked_robots_stand_and_the_other_team_is_not_an_agent() -> None:
    e = parallel_env(match="academy/pass_and_shoot", action_format="box")
    assert e.possible_agents == ["cyan_0", "cyan_1"]
    e.reset(seed=0)
    parked = next(i for i, r in enumerate(e.match.robots) if r.key() == "magenta_1")
    before = e.match.sim.pose[parked].copy()
    for _ in range(30):
        e.step({a: e.action_space(a).sample() for a in e.agents})
        if not e.agents:
            break
    assert e.match.sim.pose[parked] == pytest.approx(before, abs=0.01)  # state 0: no more than motor noise


def empty_goal(ball: tuple[float, float], robot: tuple[float, float, float] = (0.0, 0.0, 0.0)):  # type: ignore[no-untyped-def]
    """The empty_goal env reset to an exact scene (cyan_0 at ``robot``, magenta parked)."""
    e = parallel_env(match="academy/empty_goal", action_format="box")
    scene = Scene.of(ball, {(Team.CYAN, 0): robot, (Team.MAGENTA, 0): (0.0, -4.6, math.pi / 2)}, in_play())
    e.reset(seed=0, options={"scene": scene})
    return e


def test_a_goal_ends_the_episode() -> None:
    e = empty_goal((6.3, 0.0))
    _, rewards, terminations, truncations, infos = e.step({"cyan_0": STAND})
    assert terminations == {"cyan_0": True} and truncations == {"cyan_0": False}
    assert infos["cyan_0"]["end"] == "goal" and infos["cyan_0"]["score"] == {"cyan": 1, "magenta": 0}
    assert rewards["cyan_0"] >= 1.0
    assert e.agents == []


def test_the_ball_out_ends_the_episode() -> None:
    e = empty_goal((1.0, 4.3))  # beyond the touch line (y = 4 on the 12 × 8 m pitch)
    _, _, terminations, _, infos = e.step({"cyan_0": STAND})
    assert terminations == {"cyan_0": True}
    assert infos["cyan_0"]["end"] == "ball_out"


def test_the_time_limit_truncates_the_episode() -> None:
    e = empty_goal((2.0, 2.0), (-2.0, -2.0, 0.0))
    limit = e.config.scenario.time_limit
    steps = 0
    while e.agents:
        _, _, terminations, truncations, infos = e.step({"cyan_0": STAND})
        steps += 1
    assert steps == round(limit * e.config.rates.decision_hz)
    assert truncations == {"cyan_0": True} and terminations == {"cyan_0": False}
    assert infos["cyan_0"]["end"] == "time_limit"


def test_without_a_scenario_nothing_ends_early() -> None:
    e = parallel_env(match="1v1", max_cycles=5)
    e.reset(seed=0)
    assert e.scenario is None and e.learners == "both"
    while e.agents:
        *_, infos = e.step({})
    assert infos["cyan_0"]["end"] == "max_cycles"
