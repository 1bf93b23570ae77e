"""Results follow from physics, not tables: change a RobotSpec field, the result moves as it should."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from robosoccer.calibrate import max_speed_and_stop
from robosoccer.command import Command
from robosoccer.drills import Drill, DrillView, Step, run, run_batch
from robosoccer.robot.spec import NoiseSpec, RobotSpec

QUIET = RobotSpec(noise=NoiseSpec(enabled=False))
HEAVY = dataclasses.replace(QUIET, mass=30.0)
BIG_WHEELS = dataclasses.replace(QUIET, wheel=dataclasses.replace(QUIET.wheel, radius=QUIET.wheel.radius * 1.1))


def _result(results: list, name: str) -> float:
    return next(r.sim for r in results if r.name == name)


def _speed_after(spec: RobotSpec, seconds: float) -> float:
    traj = run(Drill((Step(Command(1, 0.0, 350.0), seconds),)), spec, seed=0)
    return float(np.hypot(*traj.velocity[-1, :2]))


def _chassis_stop_time(spec: RobotSpec) -> float:
    """Time from the state 0 command until the chassis is below 1 cm/s, after 4 s at 350 rpm."""
    cruise = 4.0
    traj = run(Drill((Step(Command(1, 0.0, 350.0), cruise), Step(Command(0), 3.0))), spec, seed=0)
    after = traj.t > cruise
    speed = np.hypot(traj.velocity[after, 0], traj.velocity[after, 1])
    assert speed[0] > 3.0 and (speed < 0.01).any()
    return float(traj.t[after][np.argmax(speed < 0.01)] - cruise)


def test_heavier_robot_accelerates_slower() -> None:
    # The plain PID winds its output up from the error the ramp leaves: a heavier robot lags more.
    plain = {"pid": dataclasses.replace(QUIET.pid, feedforward=0.0)}
    light = _speed_after(dataclasses.replace(QUIET, **plain), 0.8)
    heavy = _speed_after(dataclasses.replace(HEAVY, **plain), 0.8)
    assert light - heavy > 0.05  # a clear difference, m/s
    # With the ramp's feed-forward (each firmware tuned for its own robot) both follow the ramp,
    # the heavier one still a little behind.
    light, heavy = _speed_after(QUIET, 0.8), _speed_after(HEAVY, 0.8)
    assert 0.0 < light - heavy < 0.05
    assert light == pytest.approx(0.8 * 200.0 * math.pi / 30 * QUIET.wheel.radius, rel=0.1)  # the ramp's speed


def test_heavier_robot_takes_longer_to_stop() -> None:
    light, heavy = _chassis_stop_time(QUIET), _chassis_stop_time(HEAVY)
    assert heavy > light + 0.05
    # The wheels (what the encoders see) take longer too.
    wheel_light = _result(max_speed_and_stop(QUIET, 0, runs=1), "stop_time")
    wheel_heavy = _result(max_speed_and_stop(HEAVY, 0, runs=1), "stop_time")
    assert wheel_heavy > wheel_light


def test_larger_wheels_give_proportionally_higher_top_speed() -> None:
    base = _result(max_speed_and_stop(QUIET, 0, runs=1), "max_speed")
    big = _result(max_speed_and_stop(BIG_WHEELS, 0, runs=1), "max_speed")
    assert big / base == pytest.approx(1.10, abs=0.02)


STATE2_HEADINGS = (30, 45, 60, 90, 105, 120)


@pytest.fixture(scope="module")
def state2_times() -> dict[int, float]:
    """Time of one full clockwise rotation in state 2 per heading, noise off."""
    drills = [Drill((Step(Command(2, float(h), 0.0), 12.0),)) for h in STATE2_HEADINGS]
    times = {}
    for h, traj in zip(STATE2_HEADINGS, run_batch(drills, QUIET, seed=0), strict=True):
        done = np.abs(traj.pose[:, 2]) >= 2 * math.pi
        assert done.any(), f"heading {h} did not complete a turn"
        assert traj.pose[int(np.argmax(done)), 2] < 0  # clockwise
        times[h] = float(traj.t[int(np.argmax(done))])
    return times


@pytest.mark.parametrize(("low", "mid", "high"), [(30, 45, 60), (90, 105, 120)])
def test_state2_rotation_time_between_table_entries_is_between_neighbours(
    state2_times: dict[int, float], low: int, mid: int, high: int
) -> None:
    t = state2_times
    assert t[low] > t[mid] > t[high]
    # Smooth: PWM is linear in the heading, so the rotation rate at the midpoint is close to the
    # mean of the neighbours' rates.
    rate_mid = 1.0 / t[mid]
    rate_mean = 0.5 * (1.0 / t[low] + 1.0 / t[high])
    assert rate_mid == pytest.approx(rate_mean, rel=0.05)


def test_state2_rotation_time_is_monotone_in_heading(state2_times: dict[int, float]) -> None:
    times = [state2_times[h] for h in STATE2_HEADINGS]
    assert all(a > b for a, b in itertools.pairwise(times))


class _RunTo:
    """State 1 at ``heading`` until 3 m from the start, then state 0."""

    def __init__(self, heading: float) -> None:
        self.heading = heading
        self.done = False

    def __call__(self, view: DrillView) -> Command:
        self.done = self.done or math.hypot(view.pose[0], view.pose[1]) >= 3.0
        return Command(0) if self.done else Command(1, self.heading, 220.0)


def test_state1_direction_error_small_at_untested_heading_noise_off() -> None:
    heading = 20.0
    traj = run(Drill((Step(_RunTo(heading), 3.5),)), QUIET, seed=0)
    travelled = np.hypot(traj.pose[:, 0], traj.pose[:, 1])
    assert (travelled >= 3.0).any()
    x, y, _ = traj.pose[int(np.argmax(travelled >= 3.0))]
    error = abs((math.degrees(math.atan2(y, x)) - heading + 180.0) % 360.0 - 180.0)
    assert error < 1.5
