"""`MatchesVecEnv`: every learner an entry, episodes ending as SB3 expects, ranges kept."""

from __future__ import annotations

import numpy as np
import pytest
from learn_kit import needs_rl

from robosoccer.env import parallel_env
from robosoccer.match_config import load_match

pytestmark = needs_rl
STAND = np.array([-1.0, 0.0, -1.0, -1.0, -1.0], dtype=np.float32)


def test_two_learners_two_copies_four_entries_and_a_truncated_end() -> None:
    from robosoccer.learn.vec_env import MatchesVecEnv

    # Standing still, the keeper may come out and challenge cyan_1 for the ball; with the lock rule
    # that is a stuck game after 5 s, an early "stopped" end. Lock off: both copies run to 15 s.
    config = load_match("academy/pass_and_shoot", rules={"lock_time": 1000.0})
    vec = MatchesVecEnv(lambda: parallel_env(match=config, action_format="box"), 2, seed=7)
    assert vec.num_envs == 4 and vec.agents == ["cyan_0", "cyan_1"]
    first = vec.reset()
    again = MatchesVecEnv(lambda: parallel_env(match=config, action_format="box"), 2, seed=7)
    assert np.array_equal(first, again.reset())  # seeded
    steps = 0
    while True:
        vec.step_async(np.stack([STAND] * 4))
        observations, _, dones, infos = vec.step_wait()
        steps += 1
        if dones.any():
            break
    assert dones.all() and steps == 375  # standing still: both copies reach the 15 s limit together (25 Hz)
    assert all(info["TimeLimit.truncated"] for info in infos)
    assert infos[0]["episode"]["l"] == 375 and "episode" not in infos[1]
    assert infos[0]["terminal_observation"].shape == observations[0].shape
    assert [e.end for e in vec.episodes] == ["time_limit", "time_limit"]
    assert not np.array_equal(infos[0]["terminal_observation"], observations[0])  # the next episode began
    assert (vec.observed_low <= first.min(axis=0)).all() and (vec.observed_high >= first.max(axis=0)).all()


def test_it_refuses_self_play_and_the_dict_format() -> None:
    from robosoccer.learn.vec_env import MatchesVecEnv

    with pytest.raises(ValueError, match="one team"):
        MatchesVecEnv(lambda: parallel_env(match="1v1", action_format="box"), 1, seed=0)
    with pytest.raises(ValueError, match="box"):
        MatchesVecEnv(lambda: parallel_env(match="academy/empty_goal"), 1, seed=0)
