"""The compiled physics step computes the same model as the documented reference functions."""

from __future__ import annotations

import numpy as np

from robosoccer.physics import kernel, traction
from robosoccer.robot import motor
from robosoccer.robot.kinematics import Kinematics
from robosoccer.robot.spec import RobotSpec


def test_kernel_wheels_match_the_reference_functions() -> None:
    rng = np.random.default_rng(11)
    spec = RobotSpec()
    n = 7
    kin = Kinematics.from_spec(spec.wheel)
    com = rng.normal(0.0, 0.01, size=(n, 2))
    pose = np.column_stack([rng.uniform(-5, 5, n), rng.uniform(-3, 3, n), rng.uniform(-np.pi, np.pi, n)])
    velocity = np.column_stack([rng.normal(0, 1.5, n), rng.normal(0, 1.5, n), rng.normal(0, 2, n)])
    omega = rng.normal(0, 20, size=(n, 3))
    pwm = rng.uniform(-255, 255, size=(n, 3))
    k = np.full((n, 3), spec.motor.back_emf_constant) * rng.uniform(0.95, 1.05, (n, 3))
    resistance = np.full((n, 3), spec.motor.resistance) * rng.uniform(0.95, 1.05, (n, 3))
    load = rng.uniform(50, 90, size=(n, 3))
    limit = spec.wheel.friction_coefficient * load
    rolling = spec.wheel.rolling_resistance * load * spec.wheel.radius
    dt = 1 / 300

    # Reference: the array functions, step by step.
    torque_ref = motor.torque(pwm, omega, k, resistance, spec.motor, rolling)
    c, s = np.cos(pose[:, 2])[:, None], np.sin(pose[:, 2])[:, None]
    bx = kin.positions[:, 0] - com[:, 0:1]
    by = kin.positions[:, 1] - com[:, 1:2]
    rx, ry = c * bx - s * by, s * bx + c * by
    dx = c * kin.directions[:, 0] - s * kin.directions[:, 1]
    dy = s * kin.directions[:, 0] + c * kin.directions[:, 1]
    vx = velocity[:, 0:1] - velocity[:, 2:3] * ry
    vy = velocity[:, 1:2] + velocity[:, 2:3] * rx
    ground, lateral = vx * dx + vy * dy, vx * dy - vy * dx
    w = spec.wheel
    f_ref = traction.drive_force(torque_ref, omega, ground, limit, w.radius, w.inertia, w.slip_speed, dt)
    omega_ref = omega + (torque_ref - f_ref * w.radius) * dt / w.inertia
    side = traction.roller_drag(lateral, load, w.roller_drag)
    fx, fy = f_ref * dx + side * dy, f_ref * dy - side * dx

    omega_k = omega.copy()
    angle_k = np.zeros((n, 3))
    force = np.zeros((n, 2))
    torque = np.zeros(n)
    limits = motor.Limits.from_spec(spec.motor, rolling)
    kernel.wheels(
        pose, velocity, np.ascontiguousarray(bx), np.ascontiguousarray(by),
        np.tile(kin.directions[:, 0], (n, 1)), np.tile(kin.directions[:, 1], (n, 1)),
        omega_k, angle_k, motor.volts(pwm, spec.motor), k, 1.0 / resistance, limits.current,
        np.ascontiguousarray(limits.coulomb), limits.viscous, limits.inv_speed_scale, limit, load,
        w.roller_drag, 1 / traction.ROLLER_SPEED_SCALE, w.radius, w.inertia, w.slip_speed, dt, force, torque,
    )
    np.testing.assert_allclose(omega_k, omega_ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(angle_k, omega_ref * dt, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(force[:, 0], fx.sum(axis=1), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(force[:, 1], fy.sum(axis=1), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(torque, (rx * fy - ry * fx).sum(axis=1), rtol=1e-10, atol=1e-10)


def test_kernel_control_matches_encoder_and_pid_reference() -> None:
    from robosoccer.robot import encoder, pid
    from robosoccer.robot.spec import PidSpec

    rng = np.random.default_rng(5)
    n = 4
    per_rev = encoder.counts_per_rev(RobotSpec().encoder, RobotSpec().motor.gear_ratio)
    period = 1 / 150
    angle = rng.uniform(-50, 50, size=(n, 3))
    counts = np.floor(angle * per_rev / (2 * np.pi)) - rng.integers(-20, 20, size=(n, 3))
    target = rng.uniform(-300, 300, size=(n, 3))
    setpoint = target.copy()  # no ramp: compare the PID alone
    state = pid.PidState(rng.uniform(-100, 100, (n, 3)), rng.uniform(-50, 50, (n, 3)), np.zeros((n, 3)))
    gains = PidSpec()

    new_counts = encoder.counts(angle, per_rev)
    measured = encoder.speed_rpm(new_counts - counts, per_rev, period)
    expected = pid.update(
        pid.PidState(state.pwm.copy(), state.error.copy(), state.integral.copy()), setpoint, measured, gains, period, 255.0
    )

    out = np.zeros((n, 3))
    meas_k = np.zeros((n, 3))
    counts_k = counts.copy()
    closed = np.ones((n, 3), dtype=bool)
    kernel.control(
        angle, counts_k, meas_k, closed, target, setpoint.copy(), np.zeros(n, dtype=bool), np.zeros(n, dtype=bool),
        state.pwm.copy(), state.error.copy(), state.integral.copy(), per_rev, period, 1e9,
        gains.kp, gains.ki, gains.kd, 255.0, out,
    )
    np.testing.assert_array_equal(counts_k, new_counts)
    np.testing.assert_allclose(meas_k, measured, rtol=1e-12)
    np.testing.assert_allclose(out, expected, rtol=1e-12, atol=1e-12)


def test_kernel_targets_match_the_five_state_controller() -> None:
    from robosoccer.command import STATE_HEADING_LIMITS_DEG, Command
    from robosoccer.robot.motion import targets
    from robosoccer.simulation import RobotPlacement, Simulation

    rng = np.random.default_rng(8)
    commands = []
    for state in range(5):
        low, high = STATE_HEADING_LIMITS_DEG[state]
        edges = [0.0, low, high, 1.0, -1.0, 0.5, -0.5, 90.0, -90.0]
        for raw in [*edges, *rng.uniform(low, high, 12)]:
            heading = float(min(max(raw, low), high))
            for speed in (0.0, 1.0, float(rng.uniform(0, 350)), 350.0):
                commands.append(Command(state, heading, speed, bool(rng.integers(0, 2)), float(rng.uniform(0, 1))))
    sim = Simulation(RobotSpec(), [RobotPlacement(0.0, 0.0)] * len(commands), np.random.default_rng(0))
    sim.set_commands(commands)
    motion = RobotSpec().motion
    for i, command in enumerate(commands):
        wheel = targets(command, motion)
        assert tuple(sim.closed_loop[i]) == wheel.closed_loop, command
        assert tuple(sim.target[i]) == wheel.value, command  # bit for bit
        assert bool(sim.handler_on[i]) == wheel.handler_on, command
    reference = Simulation(RobotSpec(), [RobotPlacement(0.0, 0.0)] * len(commands), np.random.default_rng(0))
    for i, command in enumerate(commands):
        reference.set_command(i, command)
    for name in ("closed_loop", "target", "handler_on", "_stopping", "_kicks", "_bench"):
        np.testing.assert_array_equal(getattr(sim, name), getattr(reference, name), err_msg=name)
    assert sim._kicking == reference._kicking
