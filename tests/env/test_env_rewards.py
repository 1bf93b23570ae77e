"""Rewards: goals per team (scenario tests with an exact scene), and the shaped terms."""

from __future__ import annotations

import math

import pytest
from env_testkit import in_play, quick_match, scene, stand_still

from robosoccer.env import parallel_env
from robosoccer.env.reward import REWARDS, RewardSpec, StepFacts, team_terms
from robosoccer.game import Event, GameState, PlayMode, Team

CYAN, MAGENTA = Team.CYAN, Team.MAGENTA
SHAPED = REWARDS["shaped"]
STOPPED = GameState()


PLAY = in_play()


def facts(events: tuple[Event, ...] = (), state: GameState = PLAY, dx: float = 0.0,
          holders: frozenset[Team] = frozenset(), dt: float = 0.02) -> StepFacts:
    return StepFacts(list(events), state, dx, holders, dt)


GOAL_CYAN = Event(1.0, "goal", CYAN, 0, 6.5, 0.0)
GOAL_MAGENTA = Event(1.0, "goal", MAGENTA, 0, -6.5, 0.0, "own_goal")


@pytest.mark.parametrize(
    ("spec", "step", "team", "expected"),
    [
        (REWARDS["sparse"], facts((GOAL_CYAN,)), CYAN, (1.0, 0.0, 0.0)),
        (REWARDS["sparse"], facts((GOAL_CYAN,)), MAGENTA, (-1.0, 0.0, 0.0)),
        (REWARDS["sparse"], facts((GOAL_MAGENTA,)), MAGENTA, (1.0, 0.0, 0.0)),  # an own goal counts for the attackers
        (REWARDS["sparse"], facts(dx=3.0, holders=frozenset({CYAN})), CYAN, (0.0, 0.0, 0.0)),
        (SHAPED, facts(dx=3.0), CYAN, (0.0, 0.2 * 3.0 / 6.0, 0.0)),  # half length 6 m
        (SHAPED, facts(dx=3.0), MAGENTA, (0.0, -0.2 * 3.0 / 6.0, 0.0)),
        (SHAPED, facts(dx=3.0, state=in_play(half=2)), CYAN, (0.0, -0.2 * 3.0 / 6.0, 0.0)),  # ends changed
        (SHAPED, facts(dx=3.0, state=STOPPED), CYAN, (0.0, 0.0, 0.0)),  # a placement earns nothing
        (SHAPED, facts(holders=frozenset({CYAN})), CYAN, (0.0, 0.0, 0.02 * 0.02)),
        (SHAPED, facts(holders=frozenset({CYAN})), MAGENTA, (0.0, 0.0, -0.02 * 0.02)),
        (SHAPED, facts(holders=frozenset({CYAN, MAGENTA})), CYAN, (0.0, 0.0, 0.0)),  # contested
        (RewardSpec(goal=2.0, possession=1.0), facts((GOAL_CYAN, GOAL_CYAN), holders=frozenset({MAGENTA}), dt=0.1),
         CYAN, (4.0, 0.0, -0.1)),
    ],
)
def test_team_terms(spec: RewardSpec, step: StepFacts, team: Team, expected: tuple[float, float, float]) -> None:
    terms, collected = team_terms(spec, step, team, half_length=6.0)
    assert terms == pytest.approx((*expected, 0.0, 0.0))  # checkpoints and ball_approach are off in these specs
    assert collected == 0


def ball_in_goal(side: int, half: int, learners: str = "both") -> tuple[dict[str, float], dict[str, dict]]:
    """One step with the ball placed wholly inside the goal at ``side`` (+1 / −1), in play."""
    e = parallel_env(match=quick_match(), learners=learners, opponent=None if learners == "both" else "idle")
    goal_x = side * (e.config.pitch_spec().length / 2 + 0.3)
    e.reset(seed=0, options={"scene": scene(e, in_play(half=half), [(-2.0, 1.0, 0.0), (2.0, -1.0, math.pi)],
                                            (goal_x, 0.0))})
    _, rewards, _, _, infos = e.step(stand_still(e))
    return rewards, infos


@pytest.mark.parametrize(
    ("side", "half", "scorer"),
    [(+1, 1, "cyan"), (-1, 1, "magenta"), (+1, 2, "magenta"), (-1, 2, "cyan")],
)
def test_a_goal_gives_plus_one_for_and_minus_one_against(side: int, half: int, scorer: str) -> None:
    rewards, infos = ball_in_goal(side, half)
    other = "magenta" if scorer == "cyan" else "cyan"
    assert rewards == {f"{scorer}_0": 1.0, f"{other}_0": -1.0}
    info = infos[f"{scorer}_0"]
    assert [e["kind"] for e in info["events"]] == ["goal"]
    assert info["events"][0]["team"] == scorer
    assert info["score"][scorer] == 1 and info["score"][other] == 0
    assert info["mode"] == "stopped"
    assert info["reward_terms"] == {"goals": 1.0, "ball_progress": 0.0, "possession": 0.0, "checkpoints": 0.0,
                                    "ball_approach": 0.0}


def test_a_single_learning_team_is_rewarded_for_goals_against_it() -> None:
    rewards, _ = ball_in_goal(-1, 1, learners="cyan")  # magenta scores on cyan's goal
    assert rewards == {"cyan_0": -1.0}


def test_shaped_terms_follow_the_ball_and_the_possession() -> None:
    """Against chasers (who move the ball) every step's terms match the ground truth of state()."""
    e = parallel_env(match=quick_match("3v3", half_duration=20.0), reward="shaped", learners="cyan",
                     opponent="chaser", max_cycles=800)
    e.reset(seed=4)
    for i, agent in enumerate(e.possible_agents):
        e.action_space(agent).seed(i)
    layout = e.state_layout
    ball_x = e.state()[layout.index("ball.x")]
    progress_seen = possession_seen = 0
    while e.agents:
        _, rewards, _, _, infos = e.step({a: e.action_space(a).sample() for a in e.agents})
        state = e.state()
        terms = infos["cyan_0"]["reward_terms"]
        assert all(infos[a]["reward_terms"] == terms for a in e.possible_agents)  # shared by the team
        assert rewards["cyan_1"] == pytest.approx(sum(terms.values()))
        new_x = state[layout.index("ball.x")]
        live = PlayMode(infos["cyan_0"]["mode"]).is_live
        direction = 1.0 if state[layout.index("referee.second_half")] == 0 else -1.0
        expected = SHAPED.ball_progress * direction * (new_x - ball_x) if live else 0.0
        assert terms["ball_progress"] == pytest.approx(expected, abs=1e-6)  # state() is float32
        progress_seen += abs(expected) > 1e-4
        holds = [any(state[layout.index(f"{t}_{n}.has_ball")] for n in range(3)) for t in ("cyan", "magenta")]
        sole = {(True, False): 1.0, (False, True): -1.0}.get((holds[0], holds[1]), 0.0)
        assert terms["possession"] == pytest.approx(SHAPED.possession * 0.02 * sole)
        possession_seen += sole != 0
        ball_x = new_x
    assert progress_seen > 20 and possession_seen > 20


def test_sparse_rewards_are_zero_without_goals() -> None:
    e = parallel_env(match=quick_match(), max_cycles=150)
    e.reset(seed=0)
    while e.agents:
        _, rewards, _, _, infos = e.step({a: e.action_space(a).sample() for a in e.agents})
        if not any(ev["kind"] == "goal" for ev in infos["cyan_0"]["events"]):
            assert set(rewards.values()) == {0.0}
