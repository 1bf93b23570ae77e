"""The compiled model's scalar constants: one named record, built in one place (`build`).

Every compiled function of the model (`robosoccer.physics.step`, `robosoccer.physics.decision`
and the motion layers' `robosoccer.robot.control`, `robosoccer.robot.controller`) reads its
numbers as ``p.name`` from one element ``p = params[0]`` of a numpy structured array of dtype
`MODEL`, built here from the specs. Fields are SI unless the name carries a unit.

Why a structured array: measured on this machine (numba 0.68, numpy 2.4), the cost of calling
a compiled function from Python with one argument of each kind, best of two runs of 200,000
calls: a float64 vector 0.21 µs, a structured array 0.36 µs, a NamedTuple of ten arrays 1.9 µs
(numba types every element on each call), ten separate array arguments 0.75 µs, a plain tuple
of five arrays 0.57 µs against 0.41 µs for the five as arguments. A record keeps the names
(``p.kp``; no index constants to keep in step) for one argument's cost, and numba reads a
field inside the loop as cheaply as a vector's entry.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from robosoccer.ball import BallSpec
from robosoccer.physics import motor, traction
from robosoccer.rates import RatesSpec
from robosoccer.robot import encoder
from robosoccer.robot.spec import OCV_POINTS, RobotSpec
from robosoccer.units import GRAVITY, RPM_TO_RAD_S

_FLOATS = (
    # Motors and wheels (`robosoccer.physics.wheels`).
    "current_limit",  # driver current limit, A
    "viscous",  # viscous friction at the output, N·m per rad/s
    "inv_speed_scale",  # 1 / ω_c of the smoothed Coulomb friction, s/rad
    "roller_drag",  # sideways drag of the free rollers, fraction of the wheel's load
    "inv_roller_scale",  # 1 / sideways speed of full roller drag, s/m
    "wheel_inertia",  # kg·m²
    "slip_speed",  # v_s of the traction curve, m/s
    "physics_dt",  # s
    "slip_sigma",  # relative jitter of each wheel's friction limit per step (0: off)
    # Balls (`robosoccer.physics.rolling`).
    "ball_roll",  # rolling resistance force, N
    "ball_drag",  # linear drag, N·s/m
    # Ball handler (`robosoccer.robot.handler`).
    "seat_x",  # body-frame x of a held ball's centre, m
    "reach",  # m
    "half_mouth",  # half the mouth width, m
    "ir_range",  # m
    "stiffness",  # N/m
    "damping",  # N·s/m
    "capture_force",  # N
    "hold_force",  # N
    # Firmware: encoders, ramp, PID, driver (`robosoccer.robot.control`).
    "control_dt",  # control period, s
    "counts_per_rad",  # encoder counts per wheel radian
    "rpm_per_count",  # measured rpm per count of one control period
    "ramp_step",  # largest set-point change per control period, rpm
    "kp",  # PWM counts per rpm
    "ki",  # PWM counts per rpm·s
    "kd",  # PWM counts per rpm
    "pwm_max",  # counts
    "ff_velocity",  # the ramp's feed-forward Kv, PWM counts per rpm
    "ff_accel",  # the ramp's feed-forward Ka, PWM counts per rpm/s
    "pwm_sigma",  # PWM jitter of the motor driver, counts (0: off)
    # Battery (`robosoccer.physics.battery`).
    "battery_cells",  # cells in series
    "battery_resistance",  # internal resistance, Ω
    "percent_per_coulomb",  # state of charge per A·s drawn, % (100 / capacity in A·s)
    # Five-state controller, `robosoccer.robot.spec.MotionSpec` (`robosoccer.robot.controller`).
    "state2_heading_min_deg",
    "state2_heading_max_deg",
    "state2_pwm_min",
    "state2_pwm_max",
    "state3_heading_min_deg",
    "state3_heading_max_deg",
    "state3_speed_min_rpm",
    "state4_inner_ratio",
    "state4_default_speed_rpm",
)
_INTS = (
    "controls",  # control periods per decision period
    "substeps",  # physics steps per control period
    "pwm_row",  # row of a period's drawn noise that holds its PWM jitter
    "slip_row",  # first row of a period's drawn noise that holds its substeps' slip jitter
    "noise_rows",  # rows of drawn noise per control period
)

_ARRAYS = (
    ("cell_ocv", OCV_POINTS),  # one cell's open-circuit voltage at 0, 10, …, 100 % charge, V
)

MODEL = np.dtype(
    [(name, np.float64) for name in _FLOATS]
    + [(name, np.int64) for name in _INTS]
    + [(name, np.float64, (size,)) for name, size in _ARRAYS]
)
"""Record of every constant of the compiled model (see the field comments above)."""


def feedforward_gains(spec: RobotSpec) -> tuple[float, float]:
    """The firmware's ramp feed-forward (Kv PWM/rpm, Ka PWM per rpm/s) for robots of ``spec``,
    from its nominal figures (`PidSpec` gives the formulas), times `PidSpec.feedforward`."""
    m, wheel = spec.motor, spec.wheel
    k, resistance = m.back_emf_constant, m.resistance
    pwm_per_volt = m.pwm_max / m.rated_voltage
    load = spec.mass * wheel.radius**2 / 1.5 + wheel.inertia
    scale = spec.pid.feedforward
    kv = pwm_per_volt * k * RPM_TO_RAD_S
    ka = pwm_per_volt * resistance / k * load * RPM_TO_RAD_S
    return scale * kv, scale * ka


def build(spec: RobotSpec, ball: BallSpec, rates: RatesSpec) -> NDArray[np.void]:
    """The one record (shape (1,), dtype `MODEL`) for robots of ``spec`` and balls of ``ball``.

    With `NoiseSpec.enabled` false both jitter sigmas are 0 and no noise rows are drawn.
    """
    noise = spec.noise
    wheel, hs, m, mo = spec.wheel, spec.handler, spec.motor, spec.motion
    slip_sigma = noise.slip_sigma if noise.enabled else 0.0
    pwm_sigma = noise.pwm_sigma if noise.enabled else 0.0
    pwm_rows = 1 if pwm_sigma > 0 else 0
    control_dt = 1.0 / rates.control_hz
    per_rev = encoder.counts_per_rev(spec.encoder, m.gear_ratio)
    kv, ka = feedforward_gains(spec)
    battery = spec.battery
    params = np.zeros(1, MODEL)
    values = {
        "current_limit": m.current_limit,
        "viscous": m.viscous_friction,
        "inv_speed_scale": 1.0 / motor.FRICTION_SPEED_SCALE,
        "roller_drag": wheel.roller_drag,
        "inv_roller_scale": 1.0 / traction.ROLLER_SPEED_SCALE,
        "wheel_inertia": wheel.inertia,
        "slip_speed": wheel.slip_speed,
        "physics_dt": 1.0 / rates.physics_hz,
        "slip_sigma": slip_sigma,
        "ball_roll": ball.rolling_resistance * ball.mass * GRAVITY,
        "ball_drag": ball.mass * ball.drag,
        "seat_x": spec.seat_x(ball.radius),
        "reach": hs.reach,
        "half_mouth": hs.mouth_width / 2,
        "ir_range": hs.ir_range,
        "stiffness": hs.stiffness,
        "damping": hs.damping,
        "capture_force": hs.capture_force,
        "hold_force": hs.hold_force,
        "control_dt": control_dt,
        "counts_per_rad": per_rev / (2.0 * math.pi),
        "rpm_per_count": 60.0 / (per_rev * control_dt),
        "ramp_step": mo.accel_limit_rpm_s / rates.control_hz,
        "kp": spec.pid.kp,
        "ki": spec.pid.ki,
        "kd": spec.pid.kd,
        "pwm_max": m.pwm_max,
        "ff_velocity": kv,
        "ff_accel": ka,
        "battery_cells": float(battery.cells),
        "battery_resistance": battery.internal_resistance,
        "percent_per_coulomb": 100.0 / (battery.capacity * 3600.0),
        "cell_ocv": battery.cell_ocv,
        "pwm_sigma": pwm_sigma,
        "state2_heading_min_deg": mo.state2_heading_min_deg,
        "state2_heading_max_deg": mo.state2_heading_max_deg,
        "state2_pwm_min": mo.state2_pwm_min,
        "state2_pwm_max": mo.state2_pwm_max,
        "state3_heading_min_deg": mo.state3_heading_min_deg,
        "state3_heading_max_deg": mo.state3_heading_max_deg,
        "state3_speed_min_rpm": mo.state3_speed_min_rpm,
        "state4_inner_ratio": mo.state4_inner_ratio,
        "state4_default_speed_rpm": mo.state4_default_speed_rpm,
        "controls": rates.controls_per_decision,
        "substeps": rates.substeps,
        "pwm_row": 0,
        "slip_row": pwm_rows,
        "noise_rows": pwm_rows + (rates.substeps if slip_sigma > 0 else 0),
    }
    missing = set(_FLOATS + _INTS + tuple(name for name, _ in _ARRAYS)) - set(values)
    if missing:
        raise ValueError(f"MODEL fields not set: {sorted(missing)}")
    for name, value in values.items():
        params[name] = value
    return params
