"""Episodes: termination at full time, truncation at max_cycles, seeding, and the infos."""

from __future__ import annotations

import random

import numpy as np
import pytest
from env_testkit import quick_match

from robosoccer.env import parallel_env

INFO_KEYS = {"t", "mode", "score", "events", "returns", "end", "counters", "action_clipped", "clipped_actions",
             "reward_terms"}


def run(e, steps: int | None = None) -> tuple[int, tuple]:  # type: ignore[no-untyped-def]
    n, result = 0, ()
    while e.agents and (steps is None or n < steps):
        result = e.step({a: e.action_space(a).sample() for a in e.agents})
        n += 1
    return n, result


def test_full_time_terminates_every_agent_at_once() -> None:
    e = parallel_env(match=quick_match("3v3"))
    e.reset(seed=0)
    steps, (_, _, terminations, truncations, infos) = run(e)
    assert set(terminations) == set(e.possible_agents) and all(terminations.values())
    assert not any(truncations.values())
    assert e.agents == [] and e.match.done
    assert infos["cyan_0"]["mode"] == "full_time"
    assert "full_time" in [ev["kind"] for ev in infos["cyan_0"]["events"]]
    assert steps == e.match.decisions
    with pytest.raises(RuntimeError, match="reset"):
        e.step({})
    e.reset()
    assert e.agents == e.possible_agents


@pytest.mark.parametrize("max_cycles", [1, 7, 100])
def test_max_cycles_truncates_every_agent_at_once(max_cycles: int) -> None:
    e = parallel_env(match=quick_match(), max_cycles=max_cycles)
    for _ in range(2):
        e.reset()
        steps, (_, _, terminations, truncations, _) = run(e)
        assert steps == max_cycles
        assert all(truncations.values()) and not any(terminations.values())


def test_one_step_is_one_decision_period() -> None:
    e = parallel_env(match="3v3")
    e.reset(seed=0)
    hz = e.config.rates.decision_hz
    for k in range(1, 4):
        _, _, _, _, infos = e.step({})
        assert e.match.decisions == k and infos["cyan_0"]["t"] == pytest.approx(k / hz)


def test_seeded_resets_replay_and_unseeded_ones_follow_the_envs_own_generator() -> None:
    a, b = parallel_env(match=quick_match()), parallel_env(match=quick_match())
    a.reset(seed=11)
    assert a.match.seed == 11
    b.reset(seed=11)
    seeds_a = [a.reset()[0] and a.match.seed for _ in range(3)]
    seeds_b = [b.reset()[0] and b.match.seed for _ in range(3)]
    assert seeds_a == seeds_b and len(set(seeds_a)) == 3
    a.reset(seed=11)
    assert [a.reset()[0] and a.match.seed for _ in range(3)] == seeds_a


def test_the_global_random_state_is_neither_used_nor_changed() -> None:
    np.random.seed(0)
    random.seed(0)
    before = (np.random.get_state()[1].copy(), random.getstate())
    e = parallel_env(match=quick_match("3v3"), learners="cyan", opponent="team", perception="realistic")
    e.reset()
    e.reset(seed=3)
    first, _ = e.reset(seed=3)
    for i, agent in enumerate(e.possible_agents):
        e.action_space(agent).seed(i)
    run(e, 30)
    assert np.array_equal(np.random.get_state()[1], before[0]) and random.getstate() == before[1]
    np.random.seed(12345)  # reseeding the global generator changes nothing
    again, _ = e.reset(seed=3)
    for agent in first:
        np.testing.assert_array_equal(first[agent], again[agent])
    unseeded = [parallel_env(match=quick_match()) for _ in range(2)]
    for u in unseeded:
        u.reset()
    assert unseeded[0].match.seed != unseeded[1].match.seed  # each env draws its own entropy


def test_infos_carry_events_and_counters_and_no_wall_clock() -> None:
    e = parallel_env(match=quick_match("3v3"), learners="cyan", opponent="env_testkit:Broken")
    _, infos = e.reset(seed=0)
    assert set(infos) == set(e.possible_agents)
    assert all(set(info) == INFO_KEYS for info in infos.values())
    _, _, _, _, infos = e.step({a: {"state": 1, "speed_rpm": 100.0} for a in e.agents})
    info = infos["cyan_2"]
    assert set(info) == INFO_KEYS
    assert info["counters"]["strategy_errors"] == 3  # the three magenta robots
    assert info["counters"]["per_robot_errors"] == {"magenta_0": 1, "magenta_1": 1, "magenta_2": 1}
    assert info["counters"]["held_by_referee"] == 3  # cyan's commands during the stoppage before kick-off
    kinds = [ev["kind"] for ev in info["events"]]
    assert kinds.count("strategy_fault") == 3
    assert info["t"] == pytest.approx(0.02) and info["mode"] == "stopped"
    assert info["score"] == {"cyan": 0, "magenta": 0}
    _, _, _, _, infos = e.step({})
    # no action: each cyan robot keeps its last command (the latch), so it is held again
    assert infos["cyan_0"]["counters"]["held_by_referee"] == 6
    assert [ev["kind"] for ev in infos["cyan_0"]["events"]].count("strategy_fault") == 0  # the same faults again: one event per run of identical faults
    for _ in range(4):  # 0.1 s after the last action the watchdog stops every cyan robot
        _, _, _, _, infos = e.step({})
    assert [ev["kind"] for ev in infos["cyan_0"]["events"]].count("watchdog") == 3 + 3  # cyan's and broken magenta's
    assert infos["cyan_0"]["counters"]["held_by_referee"] == 6 + 3 * 3  # kept for 3 more steps, then state 0
    _, _, _, _, infos = e.step({})
    assert infos["cyan_0"]["counters"]["held_by_referee"] == 15  # in state 0: nothing held
