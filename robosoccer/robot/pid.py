"""Wheel speed PID of the paper (§II.B, eq. 9), in the incremental form an Arduino runs.

Each control period, with e = set point − measured speed (rpm):

    S   ← S + e·T
    pwm ← clip(pwm + Kp·e + Ki·S·T + Kd·(e − e_prev) + F, −pwm_max, pwm_max)

The output accumulates (see `PidSpec` for why this form); clamping the accumulator is the
anti-windup (a saturated output holds no more than ±pwm_max, so one period of opposite error
leaves saturation). Gains are in PWM counts per rpm. F is the ramp's feed-forward
(`feedforward`): what the set-point ramp's move of this period will need, fed to the output at
once instead of being wound up from the error the ramp leaves behind (docs/robot.md, "floor
overshoot").

State 0 "deactivates" a motor once it reads 0 rpm (paper §II.A.1, `deactivated`): its
accumulated output and last error are dropped and the bridge brakes with PWM 0, instead of
holding the PWM that balanced the floor while the chassis slid.
"""

from __future__ import annotations

import numba


@numba.njit(cache=True)
def update(  # noqa: PLR0917  one compiled formula on scalars (no allocation)
    setpoint: float,
    measured: float,
    pwm: float,
    error_prev: float,
    integral: float,
    kp: float,
    ki: float,
    kd: float,
    period: float,
    pwm_max: float,
    feed: float,
) -> tuple[float, float, float]:
    """One period of one PID: the new (pwm, error, integral) from the last ones; ``feed`` is F,
    PWM counts (`feedforward`; 0 without a ramp)."""
    error = setpoint - measured
    integral += error * period
    out = pwm + kp * error + ki * integral * period + kd * (error - error_prev) + feed
    return min(max(out, -pwm_max), pwm_max), error, integral


@numba.njit(cache=True)
def feedforward(move: float, move_prev: float, kv: float, ka: float, period: float) -> float:
    """The ramp's feed-forward F, PWM counts, for a set point the ramp moved by ``move`` rpm this
    period and ``move_prev`` the last: ``Kv·move + Ka·(move − move_prev)/T``.

    In the incremental form this adds Kv per rpm of set point (the motor's back-EMF at speed) and
    Ka per rpm/s of the ramp's slope (the torque that accelerates the robot), and takes the slope
    term off again when the ramp stops, so the speed error never has to wind the output up (and
    down again, past the set point). ``kv`` PWM/rpm, ``ka`` PWM per rpm/s, ``period`` T in s."""
    return kv * move + ka * (move - move_prev) / period


@numba.njit(cache=True)
def deactivated(stopping: bool, setpoint: float, measured: float) -> bool:
    """Whether a motor is switched off this period: state 0, set point 0 and its encoder reads 0 rpm."""
    return stopping and setpoint == 0.0 and measured == 0.0
