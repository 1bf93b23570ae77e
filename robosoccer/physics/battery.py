"""The robot's battery for one physics step: the current the drivers draw, the charge, the voltage.

One record per robot (`BATTERY`, an (n,) structured array): state of charge (percent), the
terminal voltage the motor drivers switch this step (V) and the current the pack delivered in the
last step (A). Each physics step, after the wheels (`robosoccer.physics.wheels`) have summed what
their bridges drew from the bus:

    I   = max(0, Σ_wheels d·I_m)                 (d duty cycle, I_m armature current)
    SoC ← max(0, SoC − I·dt / capacity)
    V   = cells · OCV(SoC) − I · R_int            (the next step's bridges see this V)

An H-bridge switching the bus at duty d draws d·I_m on average (power in = power out:
V·d·I_m = (d·V)·I_m). The three bridges share the bus, so a braking wheel's returned current
feeds the others first; what would flow back into the pack (net I < 0) is not stored: it is
counted as 0, neither charging the pack nor lifting its voltage (docs/robot.md, "battery").
OCV is interpolated linearly in `BatterySpec.cell_ocv` (every 10 % of charge); the model's
constants are in the params record (`robosoccer.physics.params`). The voltage uses the current of
the step just run: explicit, a 3.3 ms lag, stable because R_int·Σd²/R_m < 1 (0.17 at full duty).
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np
from numpy.typing import NDArray

from robosoccer.robot.spec import OCV_POINTS, BatterySpec

Record = Any

BATTERY = np.dtype(
    [
        ("level", np.float64),  # state of charge, percent
        ("volts", np.float64),  # terminal voltage, V
        ("current", np.float64),  # current delivered in the last physics step, A (>= 0)
    ]
)
"""One robot's battery (see the module docstring)."""


def build(spec: BatterySpec, n: int) -> NDArray[np.void]:
    """``n`` batteries at `BatterySpec.initial_level`, at rest (terminal voltage = open circuit)."""
    battery = np.zeros(n, BATTERY)
    battery["level"] = spec.initial_level
    battery["volts"] = spec.open_circuit_voltage(spec.initial_level)
    return battery


@numba.njit(cache=True)
def open_circuit(level: float, p: Record) -> float:
    """The pack's voltage at rest at ``level`` percent, V (``p``: the model record)."""
    x = min(max(level, 0.0), 100.0) * ((OCV_POINTS - 1) / 100.0)
    k = min(int(x), OCV_POINTS - 2)
    a = p.cell_ocv[k]
    volts: float = p.battery_cells * (a + (p.cell_ocv[k + 1] - a) * (x - k))
    return volts


@numba.njit(cache=True)
def drain(battery: NDArray[np.void], p: Record) -> None:
    """One physics step of every battery: ``current`` (set by the wheels) drains the charge and
    sags the terminal voltage (see the module docstring)."""
    dt = p.physics_dt
    for i in range(battery.shape[0]):
        b = battery[i]
        amps = b.current
        b.level = max(0.0, b.level - amps * dt * p.percent_per_coulomb)
        b.volts = open_circuit(b.level, p) - amps * p.battery_resistance
