"""The model written a second time, in plain numpy/Python, as test oracles for the compiled code.

Production runs only the compiled formulas (`robosoccer.robot.*` for the motion layer,
`robosoccer.physics.*` for motors, floor and balls). Each function here states one of them the
straightforward way, from the docstrings and the paper's equations; `test_oracles.py` checks
the two agree (to rounding, or bit for bit where the arithmetic is the same).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robosoccer.command import Command
from robosoccer.robot.spec import BatterySpec, HandlerSpec, KickerSpec, MotionSpec, MotorSpec, PidSpec

Array = NDArray[np.float64]

FRICTION_SPEED_SCALE = 0.5
"""ω_c of the motor's smoothed Coulomb friction, rad/s."""
ROLLER_SPEED_SCALE = 0.05
"""Sideways speed of full roller drag, m/s."""
KICK_HANDLER_PAUSE = 0.25
"""Handler release after a kick, s."""


# -- five-state controller (paper §II.A, eqs. 1–8) -------------------------------------------


@dataclass(frozen=True, slots=True)
class WheelTargets:
    """What the motion controller asks of the three wheels."""

    closed_loop: tuple[bool, bool, bool]
    value: tuple[float, float, float]
    handler_on: bool


def _speeds(a: float, b: float, c: float, handler: bool) -> WheelTargets:
    return WheelTargets((True, True, True), (a, b, c), handler)


def state1(heading_deg: float, speed_rpm: float) -> tuple[float, float, float]:
    """Eqs. (1)–(3): VA = v·cos(150 − D), VB = v·cos(30 − D), VC = v·cos(270 − D)."""
    d = heading_deg
    return (
        speed_rpm * math.cos(math.radians(150.0 - d)),
        speed_rpm * math.cos(math.radians(30.0 - d)),
        speed_rpm * math.cos(math.radians(270.0 - d)),
    )


def state2_pwm(heading_deg: float, spec: MotionSpec) -> float:
    """Eq. (4), signed: positive heading (clockwise) is a negative drive on every wheel."""
    h = abs(heading_deg)
    if h < spec.state2_heading_min_deg:
        return 0.0
    span = spec.state2_heading_max_deg - spec.state2_heading_min_deg
    pwm = (h - spec.state2_heading_min_deg) * (spec.state2_pwm_max - spec.state2_pwm_min) / span
    pwm += spec.state2_pwm_min
    return -math.copysign(pwm, heading_deg)


def state3(heading_deg: float, speed_rpm: float, spec: MotionSpec) -> tuple[float, float, float]:
    """Eqs. (5)–(8): the outer front wheel at Sp, the inner slowed with |H|; C at 0."""
    h = abs(heading_deg)
    sp = speed_rpm
    if h < spec.state3_heading_min_deg:
        slow = sp
    else:
        span = spec.state3_heading_max_deg - spec.state3_heading_min_deg
        slow = (h - spec.state3_heading_min_deg) * (spec.state3_speed_min_rpm - sp) / span + sp
    a, b = (sp, slow) if heading_deg > 0 else (slow, sp)
    return (-a, b, 0.0)


def state4(heading_deg: float, speed_rpm: float, spec: MotionSpec) -> WheelTargets:
    """Rotation about the held ball, handler on: right B off, A slow and C fast (negative)."""
    if heading_deg == 0:
        return _speeds(0.0, 0.0, 0.0, True)
    c = speed_rpm if speed_rpm > 0 else spec.state4_default_speed_rpm
    slow = spec.state4_inner_ratio * c
    if heading_deg > 0:
        return _speeds(-slow, 0.0, -c, True)
    return _speeds(0.0, slow, c, True)


def targets(command: Command, spec: MotionSpec) -> WheelTargets:
    """The wheel targets for a validated ``command``."""
    state = command.state
    if state == 0:
        return _speeds(0.0, 0.0, 0.0, command.handler)
    if state == 1:
        return _speeds(*state1(command.heading_deg, command.speed_rpm), command.handler)
    if state == 2:
        pwm = state2_pwm(command.heading_deg, spec)
        return WheelTargets((False, False, False), (pwm, pwm, pwm), command.handler)
    if state == 3:
        return _speeds(*state3(command.heading_deg, command.speed_rpm, spec), command.handler)
    return state4(command.heading_deg, command.speed_rpm, spec)


# -- firmware: encoder, ramp, PID, state 0, driver, kicker ------------------------------------


def counts(wheel_angle: Array, per_rev: float) -> Array:
    """Whole encoder counts seen for accumulated wheel angles (rad)."""
    return np.floor(wheel_angle * (per_rev / (2.0 * math.pi)))


def speed_rpm(delta_counts: Array, per_rev: float, period: float) -> Array:
    """Measured speed, rpm, from one period's count difference."""
    return delta_counts * (60.0 / (per_rev * period))


def ramp(setpoint: Array, goal: Array, step: float, at_once: bool) -> Array:
    """One period of the set-point ramp for one robot's three wheels: a straight line in
    wheel-speed space, the fastest wheel moving by at most ``step`` rpm."""
    largest = float(np.abs(goal - setpoint).max())
    if at_once or largest <= step:
        return goal.copy()
    return setpoint + (goal - setpoint) * (step / largest)


@dataclass(slots=True)
class PidState:
    """State of a bank of PIDs (arrays of one shape)."""

    pwm: Array
    error: Array
    integral: Array

    @classmethod
    def zeros(cls, shape: tuple[int, ...]) -> PidState:
        return cls(np.zeros(shape), np.zeros(shape), np.zeros(shape))


def pid_update(state: PidState, setpoint: Array, measured: Array, spec: PidSpec, period: float, pwm_max: float) -> Array:
    """Eq. (9), incremental: S += e·T; pwm = clip(pwm + Kp·e + Ki·S·T + Kd·(e − e_prev))."""
    error = setpoint - measured
    state.integral += error * period
    state.pwm += spec.kp * error + spec.ki * state.integral * period + spec.kd * (error - state.error)
    np.clip(state.pwm, -pwm_max, pwm_max, out=state.pwm)
    state.error = error
    return state.pwm.copy()


def stop(state: PidState, pwm: Array, stopping: bool, setpoint: Array, measured: Array) -> Array:
    """State 0's deactivation: a motor at set point 0 whose encoder reads 0 gets PWM 0 and its
    PID forgets its output and last error. Returns the PWM applied."""
    off = stopping & (setpoint == 0.0) & (measured == 0.0)
    state.pwm[off] = 0.0
    state.error[off] = 0.0
    return np.where(off, 0.0, pwm)


def pwm_jitter(pwm: Array, z: Array, sigma: float) -> Array:
    """The driver's PWM jitter, counts."""
    return pwm + sigma * z


def duty(pwm: Array, spec: MotorSpec) -> Array:
    """Signed duty cycle of the bridge for ``pwm`` counts (clipped to ±pwm_max)."""
    return np.clip(pwm, -spec.pwm_max, spec.pwm_max) / spec.pwm_max


def volts(pwm: Array, spec: MotorSpec, supply: Array | float | None = None) -> Array:
    """Average bridge voltage, V: the duty times the battery's ``supply`` voltage (default the
    motor's rated voltage)."""
    return duty(pwm, spec) * (spec.rated_voltage if supply is None else supply)


def feedforward(move: Array, move_prev: Array, kv: float, ka: float, period: float) -> Array:
    """The ramp's feed-forward, PWM: Kv·move + Ka·(move − move_prev)/T."""
    return kv * move + ka * (move - move_prev) / period


def battery_step(level: Array, current: Array, spec: BatterySpec, dt: float) -> tuple[Array, Array]:
    """One physics step of a battery delivering ``current`` (A): the new charge (%) and terminal
    voltage (V): SoC −= I·dt/capacity; V = cells·OCV(SoC) − I·R_int."""
    new = np.maximum(0.0, level - current * dt * 100.0 / (spec.capacity * 3600.0))
    ocv = spec.cells * np.interp(new, np.linspace(0.0, 100.0, len(spec.cell_ocv)), spec.cell_ocv)
    return new, ocv - current * spec.internal_resistance


def kicker_tick(recharge: Array, pause: Array, dt: float) -> tuple[Array, Array]:
    """Kicker timers one control period later (never below 0)."""
    return np.maximum(recharge - dt, 0.0), np.maximum(pause - dt, 0.0)


def kicker_fire(spec: KickerSpec) -> tuple[float, float]:
    """(recharge, handler pause) right after a kick, s."""
    return spec.recharge_time, KICK_HANDLER_PAUSE


def kick(
    charged: bool, power: float, pose: Array, velocity: Array, com: Array, ball: Array, seat_x: float, spec: KickerSpec
) -> tuple[float, float] | None:
    """The kicked ball's velocity (seat velocity + power·v_max along the heading), or None when
    the kicker is not charged or the ball's centre is farther than the reach from the seat."""
    heading = np.array([math.cos(pose[2]), math.sin(pose[2])])
    seat = pose[:2] + seat_x * heading
    if not charged or math.dist(ball, seat) > spec.reach:
        return None
    com_world = pose[:2] + com[0] * heading + com[1] * np.array([-heading[1], heading[0]])
    r = seat - com_world
    out = velocity[:2] + velocity[2] * np.array([-r[1], r[0]]) + power * spec.max_ball_speed * heading
    return float(out[0]), float(out[1])


# -- physics: motor, traction, rollers, slip jitter, ball rolling ------------------------------


def motor_current(
    pwm: Array, omega: Array, k: Array, resistance: Array, spec: MotorSpec, supply: Array | float | None = None
) -> Array:
    """Armature current, A: clip((V − k·ω)/R, ±I_max), V = duty × ``supply``."""
    return np.clip((volts(pwm, spec, supply) - k * omega) / resistance, -spec.current_limit, spec.current_limit)


def motor_torque(
    pwm: Array, omega: Array, k: Array, resistance: Array, spec: MotorSpec, extra_friction: Array | float = 0.0,
    supply: Array | float | None = None,
) -> Array:
    """Output torque, N·m: k·I − (T_c + extra)·tanh(ω/ω_c) − b·ω."""
    friction = (spec.friction_torque + extra_friction) * np.tanh(omega / FRICTION_SPEED_SCALE)
    return k * motor_current(pwm, omega, k, resistance, spec, supply) - friction - spec.viscous_friction * omega


def drive_force(
    motor_torque: Array, omega: Array, ground_speed: Array, limit: Array, radius: float, inertia: float,
    slip_speed: float, dt: float,
) -> Array:
    """Traction F = μN·tanh(s'/v_s), s' the slip after one implicit (linearised) wheel step."""
    slip = omega * radius - ground_speed
    tanh = np.tanh(slip / slip_speed)
    slope = limit * (1.0 - tanh * tanh) / slip_speed
    gain = slope * (dt / inertia)
    return (limit * tanh + gain * motor_torque * radius) / (1.0 + gain * radius * radius)


def roller_drag(lateral_speed: Array, load: Array, coefficient: float) -> Array:
    """Sideways drag of the free rollers, N."""
    return -coefficient * load * np.clip(lateral_speed / ROLLER_SPEED_SCALE, -1.0, 1.0)


def slip_limit(friction: Array, z: Array, sigma: float) -> Array:
    """A step's friction limit: μN·clip(1 + σ·z, 0.2, 2)."""
    return friction * np.clip(1.0 + sigma * z, 0.2, 2.0)


def ball_rolling(velocity: Array, roll_force: float, drag: float) -> Array:
    """Rolling resistance (smoothed below 2 cm/s) plus linear drag, N, (nb, 2)."""
    speed = np.hypot(velocity[:, 0], velocity[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.where(speed[:, None] > 0, velocity / speed[:, None], 0.0)
    return -drag * velocity - roll_force * np.minimum(speed / 0.02, 1.0)[:, None] * unit


# -- ball handler (paper §II.C) -----------------------------------------------------------------


def handler_force(
    pose: Array, velocity: Array, com: Array, ball: Array, ball_velocity: Array, seat_x: float, spec: HandlerSpec,
    on: bool,
) -> tuple[bool, Array, Array, float]:
    """One robot's handler: (IR sees the ball, force on the ball, force on the chassis, torque on
    the chassis about its COM). F = clip_norm(−k·(p_ball − p_seat) − c·(v_ball − v_seat), F_max)."""
    heading = np.array([math.cos(pose[2]), math.sin(pose[2])])
    left = np.array([-heading[1], heading[0]])
    seat = pose[:2] + seat_x * heading
    offset = ball - seat
    distance = float(np.hypot(*offset))
    sees = distance < spec.ir_range
    zero = np.zeros(2)
    in_mouth = float(offset @ heading) > -0.03 and abs(float(offset @ left)) < spec.mouth_width / 2
    if not on or distance >= spec.reach or not in_mouth:
        return sees, zero, zero, 0.0
    com_world = pose[:2] + com[0] * heading + com[1] * left
    r = seat - com_world
    seat_velocity = velocity[:2] + velocity[2] * np.array([-r[1], r[0]])
    force = -spec.stiffness * offset - spec.damping * (ball_velocity - seat_velocity)
    cap = spec.hold_force if sees else spec.capture_force
    norm = float(np.hypot(*force))
    if norm > cap:
        force = force * (cap / norm)
    return sees, force, -force, float(-(r[0] * force[1] - r[1] * force[0]))
