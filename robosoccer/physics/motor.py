"""DC motor with planetary gearbox, driven by the H-bridge's voltage (paper Table 1).

Output-shaft referred (the wheel axle). The armature inductance (L/R ≈ 1 ms) is far below the
physics step, so the current is quasi-static:

    I = clip((V − k·ω) / R, −I_max, I_max)    (back-EMF k·ω, driver current limit)
    T = k·I − T_c·tanh(ω/ω_c) − b·ω           (Coulomb friction smoothed near 0, viscous)

with k and R the motor's own constants (`MotorSpec`: ``k`` = V_rated/ω₀, ``R`` =
k·V_rated/T_stall), per motor and per direction of turning (`SpreadSpec` spreads them); T_c is
the motor's and gearbox's friction plus the wheel's rolling resistance. V is the bridge voltage:
the driver's duty cycle (`robosoccer.robot.driver`) times the battery's terminal voltage
(`robosoccer.physics.battery`); V = 0 shorts the bridge, so the motor brakes through its
back-EMF. Compiled; `robosoccer.physics.wheels` calls `current` and `output_torque` for every
wheel each physics step (`torque` is the two in one).
"""

from __future__ import annotations

import math

import numba

FRICTION_SPEED_SCALE = 0.5
"""ω_c, rad/s: Coulomb friction is smoothed below this wheel speed (avoids chatter at rest)."""


@numba.njit(cache=True)
def torque(  # noqa: PLR0917  one compiled formula on scalars (no allocation)
    volts: float,
    omega: float,
    k: float,
    inv_resistance: float,
    current_limit: float,
    coulomb: float,
    viscous: float,
    inv_speed_scale: float,
) -> float:
    """Output torque, N·m, at bridge voltage ``volts`` (V) and wheel speed ``omega`` (rad/s).

    ``k`` back-EMF constant (V·s/rad), ``inv_resistance`` 1/R (1/Ω), ``current_limit`` A,
    ``coulomb`` T_c (N·m), ``viscous`` b (N·m·s/rad), ``inv_speed_scale`` 1/ω_c (s/rad).
    """
    amps = current(volts, omega, k, inv_resistance, current_limit)
    return output_torque(amps, omega, k, coulomb, viscous, inv_speed_scale)


@numba.njit(cache=True)
def current(volts: float, omega: float, k: float, inv_resistance: float, current_limit: float) -> float:
    """Armature current, A: ``clip((V − k·ω)/R, −I_max, I_max)`` (arguments as for `torque`)."""
    amps = (volts - k * omega) * inv_resistance
    return min(max(amps, -current_limit), current_limit)


@numba.njit(cache=True)
def output_torque(  # noqa: PLR0917  one compiled formula on scalars (no allocation)
    amps: float, omega: float, k: float, coulomb: float, viscous: float, inv_speed_scale: float
) -> float:
    """Output torque, N·m, of armature current ``amps`` (A) at ``omega`` (rad/s): ``k·I − T_c·tanh(ω/ω_c) − b·ω``."""
    return k * amps - coulomb * math.tanh(omega * inv_speed_scale) - viscous * omega
