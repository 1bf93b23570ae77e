"""DC motor model: no-load speed, stall, current limit, back-EMF braking, symmetry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robosoccer.physics import motor
from robosoccer.robot import driver
from robosoccer.robot.spec import MotorSpec
from robosoccer.units import RPM_TO_RAD_S

FULL = 255.0


def _torque(spec: MotorSpec, pwm: float, omega: float, k: float | None = None, r: float | None = None) -> float:
    """The compiled motor (`robosoccer.physics.motor.torque`) behind the bridge at ``pwm``."""
    k = spec.back_emf_constant if k is None else k
    r = spec.resistance if r is None else r
    volts = driver.duty(pwm, spec.pwm_max) * spec.rated_voltage
    return float(
        motor.torque(
            volts, omega, k, 1.0 / r, spec.current_limit, spec.friction_torque, spec.viscous_friction,
            1.0 / motor.FRICTION_SPEED_SCALE,
        )
    )


def _zero_torque_speed(spec: MotorSpec, pwm: float = FULL) -> float:
    """Speed (rad/s) at which the motor's net torque is zero, by bisection."""
    lo, hi = 1.0, 2.0 * spec.no_load_speed_rpm * RPM_TO_RAD_S
    assert _torque(spec, pwm, lo) > 0 > _torque(spec, pwm, hi)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _torque(spec, pwm, mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def test_constants_follow_from_the_catalogue_figures() -> None:
    spec = MotorSpec()
    k = spec.rated_voltage / (spec.no_load_speed_rpm * 2 * math.pi / 60)
    assert spec.back_emf_constant == pytest.approx(k, rel=1e-12)
    assert spec.back_emf_constant == pytest.approx(0.458, abs=1e-3)
    assert spec.resistance == pytest.approx(k * spec.rated_voltage / spec.stall_torque, rel=1e-12)


def test_full_pwm_zero_torque_speed_is_no_load_speed_less_friction() -> None:
    spec = MotorSpec()
    k, r = spec.back_emf_constant, spec.resistance
    omega = _zero_torque_speed(spec)
    # Above the smoothing scale the Coulomb term is T_c: k(V − kω)/R = T_c + bω.
    expected = (k * spec.rated_voltage / r - spec.friction_torque) / (k * k / r + spec.viscous_friction)
    assert omega == pytest.approx(expected, rel=1e-9)
    rpm = omega / RPM_TO_RAD_S
    assert rpm < spec.no_load_speed_rpm
    assert rpm == pytest.approx(spec.no_load_speed_rpm, rel=0.03)


def test_frictionless_motor_runs_exactly_at_no_load_speed() -> None:
    spec = MotorSpec(friction_torque=0.0, viscous_friction=0.0)
    omega = _zero_torque_speed(spec)
    assert omega / RPM_TO_RAD_S == pytest.approx(spec.no_load_speed_rpm, rel=1e-9)


def test_full_pwm_at_rest_gives_stall_torque_not_current_limited() -> None:
    spec = MotorSpec()
    stall_current = spec.rated_voltage / spec.resistance
    assert stall_current < spec.current_limit  # 17.5 A < 20 A: the limit does not bind
    # Coulomb friction is smoothed to zero at exactly ω = 0 (tanh), so the torque is the stall torque.
    assert _torque(spec, FULL, 0.0) == pytest.approx(spec.stall_torque, rel=1e-12)
    # Just above the smoothing scale the full friction is felt.
    k, r, omega = spec.back_emf_constant, spec.resistance, 3.0
    expected = k * (spec.rated_voltage - k * omega) / r - spec.friction_torque - spec.viscous_friction * omega
    assert _torque(spec, FULL, omega) == pytest.approx(expected, abs=1e-4)


@pytest.mark.parametrize("limit", [2.0, 5.0, 10.0])
def test_current_limit_caps_torque(limit: float) -> None:
    spec = MotorSpec(current_limit=limit)
    k = spec.back_emf_constant
    assert _torque(spec, FULL, 0.0) == pytest.approx(k * limit, rel=1e-12)
    assert _torque(spec, FULL, 0.0) < MotorSpec().stall_torque
    assert _torque(spec, -FULL, 0.0) == pytest.approx(-k * limit, rel=1e-12)
    friction_free = MotorSpec(current_limit=limit, friction_torque=0.0, viscous_friction=0.0)
    assert _torque(friction_free, FULL, 0.0) / k == pytest.approx(limit)  # the current, A
    # Near no-load speed the current is small and the limit changes nothing.
    assert _torque(spec, FULL, 50.0) == pytest.approx(_torque(MotorSpec(), FULL, 50.0), rel=1e-12)


@pytest.mark.parametrize("omega", [2.0, 10.0, -10.0, 40.0])
def test_zero_pwm_brakes_through_back_emf(omega: float) -> None:
    spec = MotorSpec()
    k, r = spec.back_emf_constant, spec.resistance
    brake = -k * k * omega / r
    got = _torque(spec, 0.0, omega)
    friction = spec.friction_torque * math.tanh(omega / motor.FRICTION_SPEED_SCALE) + spec.viscous_friction * omega
    assert got == pytest.approx(brake - friction, rel=1e-12)
    assert got * omega < 0  # opposes the motion
    assert got == pytest.approx(brake, abs=spec.friction_torque + spec.viscous_friction * abs(omega) + 1e-12)


def test_negative_pwm_mirrors_positive() -> None:
    spec = MotorSpec()
    pwm = np.array([0.0, 10.0, 80.0, 180.0, 255.0, 400.0])
    omega = np.array([0.0, 0.3, -5.0, 20.0, 45.0, 60.0])
    forward = np.array([_torque(spec, a, b) for a, b in zip(pwm, omega, strict=True)])
    mirrored = np.array([_torque(spec, -a, -b) for a, b in zip(pwm, omega, strict=True)])
    np.testing.assert_allclose(mirrored, -forward, rtol=1e-12, atol=1e-12)


def test_pwm_beyond_full_scale_is_saturated() -> None:
    spec = MotorSpec()
    assert _torque(spec, 1000.0, 20.0) == _torque(spec, FULL, 20.0)
    assert _torque(spec, -1000.0, 20.0) == _torque(spec, -FULL, 20.0)


def test_torque_falls_linearly_with_speed_and_scales_with_pwm() -> None:
    spec = MotorSpec(friction_torque=0.0, viscous_friction=0.0)
    k, r = spec.back_emf_constant, spec.resistance
    half = _torque(spec, FULL / 2, 0.0)
    assert half == pytest.approx(spec.stall_torque / 2, rel=1e-12)
    slope = (_torque(spec, FULL, 30.0) - _torque(spec, FULL, 10.0)) / 20.0
    assert slope == pytest.approx(-k * k / r, rel=1e-9)
