"""The three omni wheels of every robot for one physics step: motors, traction, rollers.

One record per wheel (`WHEEL`, an (n, 3) structured array): constants set at reset (contact
offset from the centre of mass and drive direction, body frame, m; motor constants per direction
of turning; rolling radius, m; friction limit and load, N), all with the robot's manufacturing
spread (`robosoccer.robot.spread`), and the state the physics step evolves (speed ω rad/s,
angle rad, the duty cycle the motion layer sets, the bridge voltage V, the jittered friction
limit N).

`wheels` runs `robosoccer.physics.motor.current` and ``output_torque``,
`robosoccer.physics.traction.drive_force` and `roller_drag` for every wheel in one compiled loop,
sums each chassis's net force and torque and each robot's battery current (`robosoccer.physics.
battery`: the bridge voltage is the duty times the battery's terminal voltage). Frames: world
frame for poses, velocities and forces.
"""

from __future__ import annotations

import math
from typing import Any

import numba
import numpy as np
from numpy.typing import NDArray

from robosoccer.physics import motor, traction

Array = NDArray[np.float64]
Record = Any
"""One element of a numba record array: fields read by name (numpy types it as `numpy.void`)."""

WHEEL = np.dtype(
    [
        ("contact_x", np.float64),  # contact point relative to the COM, body frame, m
        ("contact_y", np.float64),
        ("drive_x", np.float64),  # unit drive direction, body frame
        ("drive_y", np.float64),
        ("back_emf", np.float64),  # k turning forward (ω > 0), V·s/rad (= N·m/A)
        ("back_emf_reverse", np.float64),  # k turning backward (ω < 0), V·s/rad
        ("inv_resistance", np.float64),  # 1/R, 1/Ω
        ("coulomb", np.float64),  # Coulomb friction of motor, gearbox and rolling resistance, N·m
        ("friction", np.float64),  # Coulomb limit μ·N of the traction, N
        ("load", np.float64),  # normal load, N
        ("radius", np.float64),  # rolling radius, m
        ("omega", np.float64),  # wheel speed, rad/s
        ("angle", np.float64),  # wheel angle since the start, rad
        ("duty", np.float64),  # the driver's duty cycle, −1..1 (set by the motion layer each control period)
        ("volts", np.float64),  # bridge voltage of the last physics step, V: duty × battery voltage
        ("limit", np.float64),  # this step's friction limit, N (`slip_jitter`)
    ]
)
"""One omni wheel: its constants and its state (see the module docstring)."""


def build(
    *, positions: Array, directions: Array, com: Array, back_emf: Array, resistance: Array, coulomb: Array,
    friction: Array, load: Array, radius: Array, back_emf_reverse: Array | None = None, angle: Array | None = None,
) -> NDArray[np.void]:
    """The (n, 3) wheel records at rest: contact ``positions`` and unit drive ``directions`` of
    each robot's wheels ((n, 3, 2), or (3, 2) for all alike; body frame, m), each robot's ``com``
    (n, 2, m); per wheel (n, 3) the motor's ``back_emf`` (V·s/rad; ``back_emf_reverse`` turning
    backward, default the same), ``resistance`` (Ω), ``coulomb`` friction (N·m), the traction's
    Coulomb limit ``friction`` (N), the ``load`` (N), the rolling ``radius`` (m) and the starting
    ``angle`` (rad, default 0)."""
    wheel = np.zeros(back_emf.shape, WHEEL)
    positions = np.broadcast_to(positions, (*back_emf.shape, 2))
    directions = np.broadcast_to(directions, (*back_emf.shape, 2))
    wheel["contact_x"] = positions[..., 0] - com[:, 0:1]
    wheel["contact_y"] = positions[..., 1] - com[:, 1:2]
    wheel["drive_x"] = directions[..., 0]
    wheel["drive_y"] = directions[..., 1]
    wheel["back_emf"] = back_emf
    wheel["back_emf_reverse"] = back_emf if back_emf_reverse is None else back_emf_reverse
    wheel["radius"] = radius
    if angle is not None:
        wheel["angle"] = angle
    wheel["inv_resistance"] = 1.0 / resistance
    wheel["coulomb"] = coulomb
    wheel["friction"] = friction
    wheel["load"] = load
    return wheel


@numba.njit(cache=True)
def slip_jitter(wheel: NDArray[np.void], z: Array, sigma: float) -> None:
    """This step's friction limits: ``friction · clip(1 + sigma·z, 0.2, 2)`` (floor texture),
    ``z`` standard normals (n, 3)."""
    for i in range(wheel.shape[0]):
        for j in range(3):
            w = wheel[i, j]
            w.limit = w.friction * min(max(z[i, j] * sigma + 1.0, 0.2), 2.0)


@numba.njit(cache=True)
def wheels(
    pose: Array,
    velocity: Array,
    wheel: NDArray[np.void],
    battery: NDArray[np.void],
    p: Record,
    jittered: bool,
    force_out: Array,
    torque_out: Array,
) -> None:
    """Motors, stick/slip traction and roller drag of every wheel for one step of ``p.physics_dt``.

    ``battery``: the (n,) `robosoccer.physics.battery.BATTERY` records (reads ``volts``, writes
    ``current``); ``p``: the model record (`robosoccer.physics.params.MODEL`); ``jittered``: use
    each wheel's ``limit`` (set by `slip_jitter`) instead of its ``friction``. Updates ``omega``,
    ``angle`` and ``volts`` in place; writes each chassis's net world-frame force (N, at the COM)
    to ``force_out`` and torque (N·m) to ``torque_out``.
    """
    dt = p.physics_dt
    gain_scale = dt / p.wheel_inertia
    for i in range(pose.shape[0]):
        c = math.cos(pose[i, 2])
        s = math.sin(pose[i, 2])
        vx0 = velocity[i, 0]
        vy0 = velocity[i, 1]
        w = velocity[i, 2]
        fx_sum = 0.0
        fy_sum = 0.0
        torque_sum = 0.0
        supply = battery[i].volts
        drawn = 0.0
        for j in range(3):
            wh = wheel[i, j]
            rx = c * wh.contact_x - s * wh.contact_y
            ry = s * wh.contact_x + c * wh.contact_y
            dx = c * wh.drive_x - s * wh.drive_y
            dy = s * wh.drive_x + c * wh.drive_y
            vx = vx0 - w * ry
            vy = vy0 + w * rx
            ground = vx * dx + vy * dy
            lateral = vx * dy - vy * dx
            om = wh.omega
            duty = wh.duty
            volts = duty * supply
            wh.volts = volts
            k = wh.back_emf if om > 0.0 or (om == 0.0 and volts >= 0.0) else wh.back_emf_reverse
            amps = motor.current(volts, om, k, wh.inv_resistance, p.current_limit)
            drawn += duty * amps
            drive = motor.output_torque(amps, om, k, wh.coulomb, p.viscous, p.inv_speed_scale)
            r = wh.radius
            cap = wh.limit if jittered else wh.friction
            force = traction.drive_force(drive, om, ground, cap, r, p.slip_speed, gain_scale)
            om += (drive - force * r) * gain_scale
            wh.omega = om
            wh.angle += om * dt
            side = traction.roller_drag(lateral, wh.load, p.roller_drag, p.inv_roller_scale)
            fx = force * dx + side * dy
            fy = force * dy - side * dx
            fx_sum += fx
            fy_sum += fy
            torque_sum += rx * fy - ry * fx
        battery[i].current = max(drawn, 0.0)
        force_out[i, 0] = fx_sum
        force_out[i, 1] = fy_sum
        torque_out[i] = torque_sum
