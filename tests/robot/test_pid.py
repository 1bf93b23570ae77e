"""Wheel PID: the incremental form by hand, clamping, and the step response on a stand."""

from __future__ import annotations

import numpy as np
import pytest
import reference

from robosoccer.robot import pid
from robosoccer.robot.spec import NoiseSpec, PidSpec, RobotSpec
from robosoccer.simulation import RobotPlacement, Simulation

PERIOD = 1.0 / 150.0


class _Pid:
    """One compiled PID (`robosoccer.robot.pid.update`) with its state, for hand-worked steps."""

    def __init__(self, spec: PidSpec, pwm_max: float = 255.0, period: float = PERIOD) -> None:
        self.spec, self.pwm_max, self.period = spec, pwm_max, period
        self.pwm = self.error = self.integral = 0.0

    def __call__(self, setpoint: float, measured: float) -> float:
        g = self.spec
        self.pwm, self.error, self.integral = pid.update(
            setpoint, measured, self.pwm, self.error, self.integral, g.kp, g.ki, g.kd, self.period, self.pwm_max, 0.0
        )
        return self.pwm


def test_two_steps_of_the_incremental_form_by_hand() -> None:
    state = _Pid(PidSpec())  # Kp 0.05, Ki 0, Kd 0.01
    # Step 1: e = 100 − 0 = 100; pwm = 0 + 0.05·100 + 0.01·(100 − 0) = 6.0
    assert state(100.0, 0.0) == pytest.approx(6.0, abs=1e-12)
    # Step 2: e = 100 − 40 = 60; pwm = 6 + 0.05·60 + 0.01·(60 − 100) = 6 + 3 − 0.4 = 8.6
    assert state(100.0, 40.0) == pytest.approx(8.6, abs=1e-12)
    assert state.error == pytest.approx(60.0)
    assert state.integral == pytest.approx((100.0 + 60.0) * PERIOD)


def test_integral_term_with_nonzero_ki() -> None:
    state = _Pid(PidSpec(kp=0.0, ki=2.0, kd=0.0), period=0.1)
    state(30.0, 0.0)
    # S = 3.0, pwm = 2·3·0.1 = 0.6
    assert state.pwm == pytest.approx(0.6)
    state(30.0, 10.0)
    # S = 3 + 2 = 5, pwm = 0.6 + 2·5·0.1 = 1.6
    assert state.pwm == pytest.approx(1.6)


def test_output_is_clamped_to_pwm_max_both_ways() -> None:
    up, down = _Pid(PidSpec()), _Pid(PidSpec())
    for _ in range(50):
        up(6000.0, 0.0)
        down(-6000.0, 0.0)
    assert (up.pwm, down.pwm) == (255.0, -255.0)
    # Anti-windup: the accumulator is clamped, so one step of opposite error leaves saturation.
    assert up(0.0, 100.0) < 255.0 and down(0.0, -100.0) > -255.0
    assert _Pid(PidSpec(), pwm_max=100.0)(1e6, 0.0) == 100.0


def test_the_compiled_pid_matches_the_reference_oracle() -> None:
    rng = np.random.default_rng(3)
    spec = PidSpec(kp=0.05, ki=0.7, kd=0.01)
    state = reference.PidState.zeros((50,))
    compiled = [_Pid(spec) for _ in range(50)]
    for _ in range(40):
        setpoint, measured = rng.uniform(-400, 400, 50), rng.uniform(-400, 400, 50)
        want = reference.pid_update(state, setpoint, measured, spec, PERIOD, 255.0)
        got = [c(s, m) for c, s, m in zip(compiled, setpoint, measured, strict=True)]
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


def _stand_response(spec: RobotSpec, seed: int, setpoint: float, seconds: float) -> tuple[np.ndarray, np.ndarray]:
    sim = Simulation(spec, [RobotPlacement(0.0, 0.0)], np.random.default_rng(seed), on_stand=[True])
    sim.set_wheel_setpoints(0, (setpoint, setpoint, setpoint))
    times, speeds = [], []
    for _ in range(int(seconds * sim.rates.control_hz)):
        sim.step_control()
        times.append(sim.time)
        speeds.append(sim.wheel_rpm()[0].copy())
    return np.asarray(times), np.asarray(speeds)


@pytest.mark.parametrize(
    ("noise", "seed"),
    [(False, 0), (True, 3)],
    ids=["noise-off", "noise-on-seed3"],
)
def test_step_response_on_a_stand_no_overshoot_settles_in_one_second(noise: bool, seed: int) -> None:
    spec = RobotSpec(noise=NoiseSpec(enabled=noise))
    setpoint = 220.0
    t, speed = _stand_response(spec, seed, setpoint, 2.0)
    assert speed.max() <= 1.02 * setpoint, "overshoot above 2 %"
    settled = t >= 1.0
    assert np.all(np.abs(speed[settled] - setpoint) <= 0.02 * setpoint), "not within 2 % after 1 s"
    # It really rises (not stuck near zero) and does so from below.
    assert speed[0].max() < 0.5 * setpoint
    assert np.all(speed[t <= 1.0].min(axis=0) < 0.5 * setpoint)


def test_step_response_in_reverse_mirrors_forward() -> None:
    spec = RobotSpec(noise=NoiseSpec(enabled=False))
    _, fwd = _stand_response(spec, 0, 150.0, 1.0)
    _, rev = _stand_response(spec, 0, -150.0, 1.0)
    # Not bitwise: the encoder counts floor(angle), so a wheel starting exactly on an edge reads
    # its first count one edge earlier backward than forward (within one count per period).
    assert np.all(rev < 0) and np.all(fwd > 0)
    np.testing.assert_allclose(rev, -fwd, atol=0.03 * 150.0)
    assert rev[-1] == pytest.approx(-150.0, rel=0.02)
