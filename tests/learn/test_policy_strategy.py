"""policy.zip and `policy:` strategies: the file round trip, the env's own observation, the
decision rate, the referee's stoppages, and bad files or team sizes."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest
from learn_kit import needs_rl, random_policy

import strategies
from robosoccer.command import STOP
from robosoccer.env import parallel_env
from robosoccer.match import Match
from robosoccer.match_config import load_match

pytestmark = needs_rl


def test_a_policy_file_round_trips(tmp_path: Path) -> None:
    from robosoccer.learn.policy import Policy

    path = random_policy(tmp_path / "policy.zip")
    a, b = Policy(path), Policy(path)
    observations = np.random.default_rng(0).uniform(-1, 1, (4, a.size)).astype(np.float32)
    assert np.array_equal(a.act(observations), b.act(observations))
    assert a.act(observations).shape == (4, 5) and np.abs(a.act(observations * 50)).max() <= 1.0
    assert a.meta.scenario == "academy/empty_goal" and a.meta.decision_hz == 25
    sampled = [a.act(observations, np.random.default_rng(s)) for s in (1, 1, 2)]
    assert np.array_equal(sampled[0], sampled[1]) and not np.array_equal(sampled[0], sampled[2])
    assert not np.array_equal(sampled[0], a.act(observations))  # the mean is not a sample
    assert np.abs(sampled[0] - a.act(observations)).max() < 6 * np.exp(-1.0)  # log_std −1


def test_a_damaged_or_foreign_file_is_one_strategy_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.zip"
    bad.write_bytes(b"not a zip")
    with pytest.raises(strategies.StrategyError, match=r"not a robosoccer policy\.zip"):
        strategies.resolve(f"policy:{bad}")
    other = tmp_path / "other.zip"
    with zipfile.ZipFile(other, "w") as archive:
        archive.writestr("policy.json", '{"format": "something/9"}')
        archive.writestr("weights.pt", b"")
    with pytest.raises(strategies.StrategyError, match="format 'something/9'"):
        strategies.resolve(f"policy:{other}")
    with pytest.raises(strategies.StrategyError, match="no policy file"):
        strategies.resolve(f"policy:{tmp_path / 'missing.zip'}")


def test_the_strategy_sees_what_the_env_shows_and_acts_as_the_policy(tmp_path: Path) -> None:
    """In the scenario itself (same rate, same scaling), each decision is the policy's action on
    the env's observation of that robot, sampled from the generator the match gives it."""
    from robosoccer.env.action import BoxActions
    from robosoccer.learn.policy import Policy

    path = random_policy(tmp_path / "policy.zip")
    player = strategies.make(f"policy:{path}")
    env = parallel_env(match="academy/empty_goal", action_format="box")
    observations, _ = env.reset(seed=4)
    player.reset(env.match.info(env.match.robots[0]), np.random.default_rng(9))
    policy, rng = Policy(path), np.random.default_rng(9)
    for _ in range(20):
        command = player.decide(env.match.observe()[0])
        action = policy.act(observations["cyan_0"][None], rng)[0]
        assert command == BoxActions().decode(action)[0]
        observations, *_ = env.step({"cyan_0": action})
        if not env.agents:
            break


def test_at_a_faster_match_rate_it_decides_at_its_own_and_holds_between(tmp_path: Path) -> None:
    path = random_policy(tmp_path / "policy.zip", seed=1)
    match = Match(load_match("1v1"), 0)  # 50 Hz: the 25 Hz policy decides every second decision
    player = strategies.make(f"policy:{path}")
    player.reset(match.info(match.robots[0]), match.strategy_rng(0))
    assert player.every == 2
    commands = []
    while len(commands) < 12:
        sense = match.observe()[0]
        command = player.decide(sense)
        if not sense.referee.stopped:
            commands.append(command)
        match.apply([command, STOP])
    assert commands[0] == commands[1] and commands[2] == commands[3] and commands[4] == commands[5]
    assert len(set(commands)) > 1
    assert all(c is STOP for c in [player.decide(s) for s in [_stopped(match)]])


def _stopped(match: Match):  # type: ignore[no-untyped-def]
    """A sense of cyan_0 while the referee stops play (the kick-off of a fresh match)."""
    fresh = Match(match.config, 1)
    sense = fresh.observe()[0]
    assert sense.referee.stopped
    return sense


def test_a_policy_for_another_team_size_is_refused_at_reset(tmp_path: Path) -> None:
    path = random_policy(tmp_path / "policy.zip")
    match = Match(load_match("3v3"), 0)
    player = strategies.make(f"policy:{path}")
    with pytest.raises(ValueError, match="trained for 1 robot"):
        player.reset(match.info(match.robots[0]), match.strategy_rng(0))


def test_a_policy_plays_in_process_like_the_baselines(tmp_path: Path) -> None:
    from robosoccer.isolation import Limits

    path = random_policy(tmp_path / "policy.zip")
    assert not Limits().isolates(f"policy:{path}")
    assert Limits().isolates("strategies.chaser:Chaser")
