"""The H-bridge motor driver: PWM counts from the Arduino → duty cycle → average voltage on the motor.

    d = clip(pwm + σ·z, −pwm_max, pwm_max) / pwm_max,    V = d · V_battery

with z a standard normal per wheel and control period (the driver's jitter, `NoiseSpec.pwm_sigma`
counts; not drawn when 0) and V_battery the battery's terminal voltage of the physics step
(`robosoccer.physics.battery`, applied in `robosoccer.physics.wheels`): the bridge switches
whatever the pack gives, so a sagging battery weakens every motor. PWM 0 shorts the bridge: the
motor brakes through its back-EMF (`robosoccer.physics.motor`).
"""

from __future__ import annotations

import numba


@numba.njit(cache=True)
def jitter(pwm: float, z: float, sigma: float) -> float:
    """The PWM (counts) the driver really applies for the commanded ``pwm``."""
    return pwm + z * sigma


@numba.njit(cache=True)
def duty(pwm: float, pwm_max: float) -> float:
    """Signed duty cycle, −1..1, for signed ``pwm`` counts (clipped to ±pwm_max)."""
    return min(max(pwm, -pwm_max), pwm_max) / pwm_max
