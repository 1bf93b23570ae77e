"""One physics step's arithmetic for every robot and ball at once, compiled with numba.

    read bodies → slip jitter → wheels (motors, traction, rollers) → batteries → ball rolling
    → handlers (motion layers) → net forces into pymunk's bulk force array

No allocation: every output array is passed in. numba (a well-kept LLVM JIT for numpy code)
is used rather than hand-written C: it compiles on first use and caches the result on disk.

The arrays travel in two plain tuples built once by `robosoccer.simulation.Simulation` (numba
types a plain tuple as fast as separate arguments; a NamedTuple costs microseconds per call):

- ``bulk`` = (state, rows, read_fields, write_fields, records): pymunk.batch's body array
  `robosoccer.physics.world.Bulk.state`, the pymunk rows of the robots then of the balls, the
  columns of x, angle, vx, ω in a state row, the columns of fx, torque in a row of ``records``,
  and the force array `Bulk.records` pymunk reads;
- ``bodies`` = (pose, velocity, ball_position, ball_velocity, com, ball_of, robot_force,
  robot_torque, ball_force, battery): robot poses (n, 3: world m, rad) and velocities (n, 3:
  m/s, rad/s), ball positions and velocities (nb, 2), each robot's body-frame COM (n, 2, m) and
  the ball its handler acts on, scratch for the summed forces (N) and torques (N·m), and each
  robot's battery (`robosoccer.physics.battery.BATTERY` records).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from robosoccer.physics.battery import drain
from robosoccer.physics.rolling import ball_rolling
from robosoccer.physics.wheels import slip_jitter, wheels
from robosoccer.robot.handler import pull

Array = NDArray[np.float64]
Bulk = tuple[Array, NDArray[np.int64], NDArray[np.int64], NDArray[np.int64], Array]
Bodies = tuple[Array, Array, Array, Array, Array, NDArray[np.int64], Array, Array, Array, NDArray[np.void]]


@numba.njit(cache=True)
def read_bodies(bulk: Bulk, bodies: Bodies) -> None:
    """Copy robot poses/velocities and ball positions/velocities out of pymunk's body array."""
    data, rows, fields, _, _ = bulk
    pose, velocity, ball_position, ball_velocity = bodies[0], bodies[1], bodies[2], bodies[3]
    x, a, v, w = fields[0], fields[1], fields[2], fields[3]
    n = pose.shape[0]
    for i in range(n):
        r = rows[i]
        pose[i, 0] = data[r, x]
        pose[i, 1] = data[r, x + 1]
        pose[i, 2] = data[r, a]
        velocity[i, 0] = data[r, v]
        velocity[i, 1] = data[r, v + 1]
        velocity[i, 2] = data[r, w]
    for b in range(ball_position.shape[0]):
        r = rows[n + b]
        ball_position[b, 0] = data[r, x]
        ball_position[b, 1] = data[r, x + 1]
        ball_velocity[b, 0] = data[r, v]
        ball_velocity[b, 1] = data[r, v + 1]


@numba.njit(cache=True)
def physics_step(
    bulk: Bulk,
    bodies: Bodies,
    wheel: NDArray[np.void],
    robots: NDArray[np.void],
    noise: Array,
    params: NDArray[np.void],
    period: int,
    noise_row: int,
) -> None:
    """One physics step's arithmetic (see the module docstring for ``bulk`` and ``bodies``).

    ``wheel``: (n, 3) `robosoccer.physics.wheels.WHEEL` records; ``robots``: the motion layers'
    (n,) records (`robosoccer.robot.motion_layer.ROBOT_LAYER`: handler on, kick pause, IR out);
    ``noise[period, noise_row]``: standard normals (n, 3) that jitter each wheel's friction
    limit (not read when ``p.slip_sigma`` is 0); ``params``: the model record.
    """
    p = params[0]
    read_bodies(bulk, bodies)
    _, rows, _, write_fields, records = bulk
    pose, velocity, ball_position, ball_velocity, com, ball_of, robot_force, robot_torque, ball_force, battery = bodies
    jittered = p.slip_sigma > 0.0
    if jittered:
        slip_jitter(wheel, noise[period, noise_row], p.slip_sigma)
    wheels(pose, velocity, wheel, battery, p, jittered, robot_force, robot_torque)
    drain(battery, p)
    ball_rolling(ball_velocity, p.ball_roll, p.ball_drag, ball_force)
    pull(pose, velocity, com, ball_position, ball_velocity, ball_of, robots, p, robot_force, robot_torque, ball_force)
    f, t = write_fields[0], write_fields[1]
    n = pose.shape[0]
    for i in range(n):
        r = rows[i]
        records[r, f] = robot_force[i, 0]
        records[r, f + 1] = robot_force[i, 1]
        records[r, t] = robot_torque[i]
    for b in range(ball_force.shape[0]):
        r = rows[n + b]
        records[r, f] = ball_force[b, 0]
        records[r, f + 1] = ball_force[b, 1]
