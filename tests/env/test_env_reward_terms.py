"""The teaching terms (checkpoints, ball_approach, possession, goals) on scripted scenes, the
per-team returns in the infos, reward term lists, and the team-frame state."""

from __future__ import annotations

import math

import numpy as np
import pytest
from env_testkit import in_play, quick_match, scene

from robosoccer.env import parallel_env
from robosoccer.env.reward import checkpoint_bands
from robosoccer.game import Team
from robosoccer.reward_spec import DEFAULT_WEIGHTS, RewardSpec, parse_reward
from robosoccer.scene import Scene

HOLD = np.array([-1.0, 0.0, -1.0, 1.0, -1.0], dtype=np.float32)
"""Box action: state 0, handler on."""
FORWARD = np.array([-0.4, 0.0, 1.0, -1.0, -1.0], dtype=np.float32)
"""Box action: state 1 straight ahead at full speed, handler off."""
BACK = np.array([-0.4, 1.0, 1.0, -1.0, -1.0], dtype=np.float32)
"""Box action: state 1 straight back at full speed."""
KICK = np.array([-1.0, 0.0, -1.0, 1.0, 1.0], dtype=np.float32)
"""Box action: state 0, handler on, full kick."""
HALF = 6.0
"""Half the length of the 12 m pitch of 1v1 and the academy, m."""


def single(reward: str | RewardSpec, robot: tuple[float, float, float], ball: tuple[float, float]):  # type: ignore[no-untyped-def]
    """cyan_0 learning alone on the 1v1 pitch against an idle magenta far away, from an exact
    in-play scene."""
    e = parallel_env(match=quick_match(half_duration=60.0), learners="cyan", opponent="idle", action_format="box",
                     reward=reward)
    e.reset(seed=0, options={"scene": scene(e, in_play(), [robot, (-5.0, -3.5, 0.0)], ball)})
    return e


def seat(e) -> float:  # type: ignore[no-untyped-def]
    return e.config.robot.seat_x(e.config.ball.radius)


def test_checkpoint_bands_are_google_research_football_s() -> None:
    assert [checkpoint_bands(d) for d in (1.2, 0.99, 0.95, 0.9, 0.5, 0.19, 0.0)] == [0, 1, 1, 2, 6, 10, 10]


def test_checkpoints_pay_each_band_once_while_the_team_controls_the_ball_and_the_rest_at_a_goal() -> None:
    e = single("checkpoints", (3.5, 0.0, 0.0), (3.5 + 0.0, 0.0))
    x = 3.5 + seat(e)
    e.reset(seed=0, options={"scene": scene(e, in_play(), [(3.5, 0.0, 0.0), (-5.0, -3.5, 0.0)], (x, 0.0))})
    _, rewards, _, _, infos = e.step({"cyan_0": HOLD})
    ball_x = float(e.match.sim.ball_position[0, 0])
    bands = checkpoint_bands(abs(HALF - ball_x) / HALF)
    assert bands == 8
    assert infos["cyan_0"]["reward_terms"]["checkpoints"] == pytest.approx(bands / 10)
    assert rewards["cyan_0"] == pytest.approx(bands / 10)
    for _ in range(3):  # holding on where it is: nothing more
        _, rewards, _, _, infos = e.step({"cyan_0": HOLD})
        assert infos["cyan_0"]["reward_terms"]["checkpoints"] == 0.0
    paid = bands / 10
    while e.agents:  # kick it into the empty goal: the goal, and every band not yet paid
        _, rewards, _, _, infos = e.step({"cyan_0": KICK})
        paid += infos["cyan_0"]["reward_terms"]["checkpoints"]
        if infos["cyan_0"]["score"]["cyan"]:
            break
    assert infos["cyan_0"]["reward_terms"]["goals"] == 1.0
    assert paid == pytest.approx(1.0)
    assert infos["cyan_0"]["returns"]["cyan"] == pytest.approx(2.0)


def test_checkpoints_pay_nothing_without_the_ball() -> None:
    e = single("checkpoints", (-3.0, 0.0, 0.0), (4.5, 0.0))  # the ball near the goal, nobody at it
    for _ in range(5):
        _, rewards, _, _, _infos = e.step({"cyan_0": HOLD})
        assert rewards["cyan_0"] == 0.0


@pytest.mark.parametrize(("action", "sign"), [(FORWARD, +1), (BACK, -1), (HOLD, 0)])
def test_ball_approach_is_the_nearest_robot_s_distance_gained(action: np.ndarray, sign: int) -> None:
    e = single("ball_approach", (0.0, 0.0, 0.0), (2.5, 0.0))
    sim = e.match.sim

    def distance() -> float:
        return float(np.hypot(*(sim.pose[0, :2] - sim.ball_position[0])))

    before, total = distance(), 0.0
    for _ in range(40):
        _, _rewards, _, _, infos = e.step({"cyan_0": action})
        total += infos["cyan_0"]["reward_terms"]["ball_approach"]
    gained = (before - distance()) / HALF
    assert total == pytest.approx(gained, abs=1e-12)
    if sign:
        assert sign * total > 0.01  # at least 6 cm in 0.8 s
    else:
        assert abs(total) < 1e-3


def test_ball_approach_counts_only_the_team_s_own_robots() -> None:
    e = single("ball_approach", (-3.0, 0.0, 0.0), (2.5, 0.0))
    e.reset(seed=0, options={"scene": scene(e, in_play(), [(-3.0, 0.0, 0.0), (4.0, 0.0, math.pi)], (2.5, 0.0))})
    _, _rewards, _, _, infos = e.step({"cyan_0": HOLD})
    assert abs(infos["cyan_0"]["reward_terms"]["ball_approach"]) < 1e-4  # magenta nearer the ball counts not


def test_possession_is_plus_for_the_holder_and_minus_for_the_other_team() -> None:
    e = parallel_env(match=quick_match(half_duration=60.0), action_format="box", reward="possession")
    s = seat(e)
    e.reset(seed=0, options={"scene": scene(e, in_play(), [(0.0, 0.0, 0.0), (-4.0, 2.0, 0.0)], (s, 0.0))})
    for _ in range(3):
        _, rewards, _, _, _infos = e.step({"cyan_0": HOLD, "magenta_0": HOLD})
    assert e.match.sim.ir[0]
    dt = 1 / e.config.rates.decision_hz
    assert rewards == {"cyan_0": pytest.approx(DEFAULT_WEIGHTS.possession * dt),
                       "magenta_0": pytest.approx(-DEFAULT_WEIGHTS.possession * dt)}


def test_returns_sum_each_team_s_rewards_in_self_play() -> None:
    e = parallel_env(match=quick_match(half_duration=20.0), action_format="box", reward="academy", max_cycles=300)
    e.reset(seed=2)
    for i, agent in enumerate(e.possible_agents):
        e.action_space(agent).seed(i)
    sums = {"cyan": 0.0, "magenta": 0.0}
    while e.agents:
        _, rewards, _, _, infos = e.step({a: e.action_space(a).sample() for a in e.agents})
        for agent, reward in rewards.items():
            sums[agent.split("_")[0]] += reward
    assert infos["cyan_0"]["returns"] == pytest.approx(sums)
    assert sums["cyan"] != pytest.approx(-sums["magenta"])  # checkpoints and ball_approach: each team's own


def test_reward_term_lists() -> None:
    assert parse_reward("scoring,checkpoints") == RewardSpec(goal=1.0, checkpoints=DEFAULT_WEIGHTS.checkpoints)
    assert parse_reward("ball_approach").goal == 0.0
    assert parse_reward("sparse") == RewardSpec()
    with pytest.raises(ValueError, match="'scoring,chekpoints'"):
        parse_reward("scoring,chekpoints")
    with pytest.raises(ValueError, match="preset"):
        parallel_env(match=quick_match(), reward="")


def test_an_academy_scenario_brings_its_own_reward_and_learners() -> None:
    e = parallel_env(match="academy/empty_goal")
    assert e.reward_spec == e.config.scenario.reward
    assert e.reward_spec.checkpoints > 0 and e.reward_spec.ball_approach > 0
    assert e.learners == "cyan" and e.opponent == "idle"


def test_the_team_state_is_the_same_for_mirrored_set_ups() -> None:
    """Cyan in the first half and magenta in the second, in the same situation of their own."""
    states = {}
    for team, half, sign in ((Team.CYAN, 1, 1.0), (Team.MAGENTA, 1, -1.0), (Team.CYAN, 2, -1.0)):
        e = parallel_env(match=quick_match(), state_frame=team.value)
        own, other = (1.2 * sign, 0.5 * sign, 0.0 if sign > 0 else math.pi), (-2.0 * sign, -1.0 * sign, 0.3)
        robots = [own, other] if team is Team.CYAN else [other, own]
        e.reset(seed=0, options={"scene": scene(e, in_play(half=half), robots, (2.0 * sign, 0.4 * sign))})
        states[(team, half)] = e.state()
        layout = e.state_layout
        assert e.state_space.contains(states[(team, half)])
    assert layout.fields[layout.index("own_0.x")].name == "own_0.x"
    cyan = states[(Team.CYAN, 1)]
    magenta = states[(Team.MAGENTA, 1)]
    second = states[(Team.CYAN, 2)]
    angle = layout.index("opponent_0.cos_angle")
    for other in (magenta, second):
        mask = np.ones(layout.size, bool)
        mask[[angle, angle + 1]] = False  # the opponent's facing differs (0.3 rad in the world both times)
        mask[layout.index("referee.second_half")] = False
        assert other[mask] == pytest.approx(cyan[mask], abs=1e-6)
    assert cyan[layout.index("own_0.x")] == pytest.approx(1.2 / HALF)
    assert second[layout.index("referee.second_half")] == 1.0


def test_a_state_frame_must_be_known() -> None:
    with pytest.raises(ValueError, match="state_frame"):
        parallel_env(match=quick_match(), state_frame="team")
    assert parallel_env(match=quick_match()).state_layout.index("cyan_0.x") == 4


def test_an_in_goal_scene_without_scenario_still_gives_one_for_the_goal() -> None:
    e = parallel_env(match=quick_match(), reward="sparse")
    e.reset(seed=0, options={"scene": Scene.of((6.3, 0.0), {(Team.CYAN, 0): (0.0, 0.0, 0.0),
                                                              (Team.MAGENTA, 0): (-3.0, 0.0, 0.0)}, in_play())})
    _, rewards, terminations, *_ = e.step({})
    assert rewards == {"cyan_0": 1.0, "magenta_0": -1.0} and terminations == {"cyan_0": False, "magenta_0": False}
