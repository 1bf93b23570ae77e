"""One control period of every motion layer: what the robot's Arduinos do at `RatesSpec.control_hz`.

In this order, for every robot (records of `robosoccer.robot.motion_layer`):

1. the encoders read the wheels (`robosoccer.robot.encoder.read`);
2. the set points ramp toward the controller's targets (`robosoccer.robot.ramp.scale`);
3. the incremental PID, with the ramp's feed-forward (`robosoccer.robot.pid.feedforward`), sets
   each closed-loop wheel's PWM (`robosoccer.robot.pid.update`), and state 0 deactivates a
   stopped motor (`robosoccer.robot.pid.deactivated`); an open-loop wheel (state 2) takes its
   PWM as given, its PID held at rest;
4. the driver's PWM jitter and the duty cycle into each physics wheel's ``duty``
   (`robosoccer.robot.driver`; the physics step multiplies it by the battery's voltage);
5. the kickers' timers (`robosoccer.robot.kicker.tick`).

Kicks fire between control periods, from Python (`robosoccer.simulation.Simulation`).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from robosoccer.robot import driver, encoder, kicker, pid, ramp

Records = NDArray[np.void]


@numba.njit(cache=True)
def control_period(
    layers: Records, robots: Records, wheel: Records, noise: NDArray[np.float64], params: Records, period: int
) -> None:
    """Steps 1–5 for every robot, in place. ``layers`` (n, 3) wheel records and ``robots`` (n,)
    of the motion layers; ``wheel`` (n, 3) records of `robosoccer.physics.wheels.WHEEL` (reads
    ``angle``, writes ``duty``); ``noise[period, p.pwm_row]`` standard normals (n, 3) of the
    driver's jitter (not read when ``p.pwm_sigma`` is 0); ``params``: the model record."""
    p = params[0]
    n = layers.shape[0]
    for i in range(n):
        robot = robots[i]
        largest = 0.0
        for j in range(3):
            w = layers[i, j]
            count, rpm = encoder.read(wheel[i, j].angle, w.counts, p.counts_per_rad, p.rpm_per_count)
            w.measured_rpm = rpm
            w.counts = count
            goal = w.target if w.closed_loop else 0.0
            largest = max(largest, abs(goal - w.setpoint))
        at_once = robot.stopping or robot.bench
        step = ramp.scale(largest, p.ramp_step, at_once)
        for j in range(3):
            w = layers[i, j]
            goal = w.target if w.closed_loop else 0.0
            move = (goal - w.setpoint) * step
            w.setpoint += move
            if not w.closed_loop:
                w.pid_pwm = 0.0
                w.pid_error = 0.0
                w.pid_integral += w.setpoint * p.control_dt
                w.ramp_move = 0.0
                w.pwm = w.target
                continue
            if at_once:  # a stepped set point is not the ramp's: nothing to feed forward
                move = 0.0
            feed = pid.feedforward(move, w.ramp_move, p.ff_velocity, p.ff_accel, p.control_dt)
            w.ramp_move = move
            out, error, integral = pid.update(
                w.setpoint, w.measured_rpm, w.pid_pwm, w.pid_error, w.pid_integral, p.kp, p.ki, p.kd,
                p.control_dt, p.pwm_max, feed,
            )
            w.pid_integral = integral
            w.pid_pwm = out
            w.pid_error = error
            if pid.deactivated(robot.stopping, w.setpoint, w.measured_rpm):
                out = 0.0
                w.pid_pwm = 0.0
                w.pid_error = 0.0
            w.pwm = out
    if p.pwm_sigma > 0.0:
        z = noise[period, p.pwm_row]
        for i in range(n):
            for j in range(3):
                layers[i, j].pwm = driver.jitter(layers[i, j].pwm, z[i, j], p.pwm_sigma)
    for i in range(n):
        for j in range(3):
            wheel[i, j].duty = driver.duty(layers[i, j].pwm, p.pwm_max)
    kicker.tick(robots, p.control_dt)
