"""Every formula of the compiled model agrees with its numpy oracle in `reference.py`.

The compiled functions are the only implementation production runs; these tests call each one
(directly, or through the bank call that runs it) on random inputs and compare.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import reference

from robosoccer.ball import BallSpec
from robosoccer.command import STATE_HEADING_LIMITS_DEG, Command
from robosoccer.physics import battery as batteries
from robosoccer.physics import motor, params, rolling, traction
from robosoccer.physics.wheels import WHEEL, slip_jitter, wheels
from robosoccer.physics.wheels import build as build_wheels
from robosoccer.rates import RatesSpec
from robosoccer.robot import driver, encoder, handler, kicker, pid, ramp
from robosoccer.robot.control import control_period
from robosoccer.robot.kicker import KickerBank
from robosoccer.robot.kinematics import Kinematics
from robosoccer.robot.motion_layer import ROBOT_LAYER, MotionLayers
from robosoccer.robot.spec import NoiseSpec, RobotSpec

SPEC = RobotSpec()
QUIET = RobotSpec(noise=NoiseSpec(enabled=False))


def _params(spec: RobotSpec = SPEC, **fields: float) -> np.ndarray:
    """The model record; a period's drawn noise must then have ``noise_rows`` rows (numba does
    not check bounds), or the spec be QUIET."""
    p = params.build(spec, BallSpec(), RatesSpec())
    for name, value in fields.items():
        p[name] = value
    return p


# -- five-state controller ---------------------------------------------------------------------


def _commands(rng: np.random.Generator) -> list[Command]:
    out = []
    for state in range(5):
        low, high = STATE_HEADING_LIMITS_DEG[state]
        edges = [0.0, low, high, 1.0, -1.0, 0.5, -0.5, 90.0, -90.0]
        for raw in [*edges, *rng.uniform(low, high, 12)]:
            heading = float(min(max(raw, low), high))
            for speed in (0.0, 1.0, float(rng.uniform(0, 350)), 350.0):
                out.append(Command(state, heading, speed, bool(rng.integers(0, 2)), float(rng.uniform(0, 1))))
    return out


def test_compiled_targets_equal_the_reference_controller_bit_for_bit() -> None:
    commands = _commands(np.random.default_rng(8))
    layers = MotionLayers(len(commands), SPEC, _params())
    layers.command(commands)
    for i, command in enumerate(commands):
        wheel = reference.targets(command, SPEC.motion)
        assert tuple(layers.closed_loop[i]) == wheel.closed_loop, command
        assert tuple(layers.target[i]) == wheel.value, command  # bit for bit
        assert bool(layers.handler_on[i]) == wheel.handler_on, command
        assert bool(layers.stopping[i]) == (command.state == 0)
        assert layers.kicks[i] == command.kick
    one = MotionLayers(len(commands), SPEC, _params())
    for i, command in enumerate(commands):
        one.command_one(i, command)
    np.testing.assert_array_equal(one.wheels, layers.wheels)
    np.testing.assert_array_equal(one.robots, layers.robots)
    assert one.kicking == layers.kicking is True


# -- one control period: encoder, ramp, PID, state 0, driver, kicker ----------------------------


def _period_inputs(n: int, rng: np.random.Generator, p: np.ndarray) -> tuple[MotionLayers, np.ndarray]:
    layers = MotionLayers(n, SPEC, p)
    wheel = np.zeros((n, 3), WHEEL)
    wheel["angle"] = rng.uniform(-50, 50, size=(n, 3))
    per_rev = encoder.counts_per_rev(SPEC.encoder, SPEC.motor.gear_ratio)
    layers.counts[:] = reference.counts(wheel["angle"], per_rev) - rng.integers(-20, 20, size=(n, 3))
    layers.target[:] = rng.uniform(-300, 300, size=(n, 3))
    layers.setpoint[:] = rng.uniform(-300, 300, size=(n, 3))
    layers.pid_pwm[:] = rng.uniform(-100, 100, (n, 3))
    layers.pid_error[:] = rng.uniform(-50, 50, (n, 3))
    layers.pid_integral[:] = rng.uniform(-5, 5, (n, 3))
    layers.stopping[:] = False
    return layers, wheel


def test_encoder_counting_matches_the_reference() -> None:
    rng = np.random.default_rng(5)
    per_rev = encoder.counts_per_rev(SPEC.encoder, SPEC.motor.gear_ratio)
    p = _params()[0]
    for angle, previous in zip(rng.uniform(-80, 80, 200), rng.integers(-8000, 8000, 200), strict=True):
        count, rpm = encoder.read(angle, float(previous), p["counts_per_rad"], p["rpm_per_count"])
        want = reference.counts(np.array([angle]), per_rev)[0]
        assert count == want
        assert rpm == pytest.approx(reference.speed_rpm(np.array([want - previous]), per_rev, 1 / 150)[0], rel=1e-12)


def test_ramp_matches_the_reference() -> None:
    rng = np.random.default_rng(6)
    n = 12
    p = _params(QUIET)
    layers, wheel = _period_inputs(n, rng, p)
    layers.target[:4] = layers.setpoint[:4] + rng.uniform(-0.5, 0.5, (4, 3))  # within one step
    layers.stopping[8:10] = True
    layers.bench[10:] = True
    before = layers.setpoint.copy()
    control_period(layers.wheels, layers.robots, wheel, np.zeros((1, 1, n, 3)), p, 0)
    step = float(p["ramp_step"][0])
    for i in range(n):
        at_once = bool(layers.stopping[i] or layers.bench[i])
        want = reference.ramp(before[i], layers.target[i], step, at_once)
        np.testing.assert_allclose(layers.setpoint[i], want, rtol=1e-12, atol=1e-9)
    assert ramp.scale(10.0, 2.0, False) == 0.2
    assert ramp.scale(10.0, 2.0, True) == 1.0
    assert ramp.scale(0.0, 2.0, False) == 1.0


def test_pid_and_encoder_in_a_period_match_the_reference() -> None:
    rng = np.random.default_rng(5)
    n = 6
    p = _params(QUIET, ramp_step=1e9, ff_velocity=0.0, ff_accel=0.0)  # no ramp: compare the PID alone
    layers, wheel = _period_inputs(n, rng, p)
    per_rev = encoder.counts_per_rev(SPEC.encoder, SPEC.motor.gear_ratio)
    new_counts = reference.counts(wheel["angle"], per_rev)
    measured = reference.speed_rpm(new_counts - layers.counts, per_rev, 1 / 150)
    state = reference.PidState(layers.pid_pwm.copy(), layers.pid_error.copy(), layers.pid_integral.copy())
    expected = reference.pid_update(state, layers.target.copy(), measured, SPEC.pid, 1 / 150, 255.0)
    control_period(layers.wheels, layers.robots, wheel, np.zeros((1, 1, n, 3)), p, 0)
    np.testing.assert_array_equal(layers.counts, new_counts)
    np.testing.assert_allclose(layers.measured_rpm, measured, rtol=1e-12)
    np.testing.assert_allclose(layers.pwm, expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(layers.pid_integral, state.integral, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(wheel["duty"], reference.duty(expected, SPEC.motor), rtol=1e-12, atol=1e-12)


def test_ramp_feedforward_in_a_period_matches_the_reference() -> None:
    rng = np.random.default_rng(15)
    n = 8
    p = _params(QUIET)
    layers, wheel = _period_inputs(n, rng, p)
    layers.wheels["ramp_move"] = rng.uniform(-1.5, 1.5, (n, 3))
    layers.bench[6:] = True  # stepped set points: nothing fed forward, the last move taken off
    per_rev = encoder.counts_per_rev(SPEC.encoder, SPEC.motor.gear_ratio)
    measured = reference.speed_rpm(reference.counts(wheel["angle"], per_rev) - layers.counts, per_rev, 1 / 150)
    before, previous = layers.setpoint.copy(), layers.wheels["ramp_move"].copy()
    step = float(p["ramp_step"][0])
    kv, ka = params.feedforward_gains(QUIET)
    assert (float(p["ff_velocity"][0]), float(p["ff_accel"][0])) == (kv, ka)
    assert kv == pytest.approx(255 / 24 * QUIET.motor.back_emf_constant * np.pi / 30, rel=1e-12)
    state = reference.PidState(layers.pid_pwm.copy(), layers.pid_error.copy(), layers.pid_integral.copy())
    control_period(layers.wheels, layers.robots, wheel, np.zeros((1, 1, n, 3)), p, 0)
    for i in range(n):
        at_once = bool(layers.bench[i])
        setpoint = reference.ramp(before[i], layers.target[i], step, at_once)
        move = np.zeros(3) if at_once else setpoint - before[i]
        one = reference.PidState(state.pwm[i].copy(), state.error[i].copy(), state.integral[i].copy())
        plain = reference.pid_update(one, setpoint, measured[i], SPEC.pid, 1 / 150, 1e12)
        want = np.clip(plain + reference.feedforward(move, previous[i], kv, ka, 1 / 150), -255.0, 255.0)
        np.testing.assert_allclose(layers.pwm[i], want, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(layers.wheels["ramp_move"][i], move, rtol=1e-9, atol=1e-9)
    assert pid.feedforward(2.0, 0.5, 0.5, 0.3, 0.01) == pytest.approx(0.5 * 2.0 + 0.3 * 1.5 / 0.01)


def test_state0_stop_matches_the_reference() -> None:
    rng = np.random.default_rng(3)
    n = 8
    p = _params(QUIET)
    layers, wheel = _period_inputs(n, rng, p)
    layers.target[:] = 0.0
    layers.setpoint[:] = 0.0
    layers.stopping[: n // 2] = True
    per_rev = encoder.counts_per_rev(SPEC.encoder, SPEC.motor.gear_ratio)
    still = rng.random((n, 3)) < 0.5  # these wheels read 0 rpm this period
    layers.counts[still] = reference.counts(wheel["angle"], per_rev)[still]
    measured = reference.speed_rpm(reference.counts(wheel["angle"], per_rev) - layers.counts, per_rev, 1 / 150)
    state = reference.PidState(layers.pid_pwm.copy(), layers.pid_error.copy(), layers.pid_integral.copy())
    pwm = reference.pid_update(state, np.zeros((n, 3)), measured, SPEC.pid, 1 / 150, 255.0)
    expected = reference.stop(state, pwm, layers.stopping.copy()[:, None], np.zeros((n, 3)), measured)
    control_period(layers.wheels, layers.robots, wheel, np.zeros((1, 1, n, 3)), p, 0)
    np.testing.assert_allclose(layers.pwm, expected, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(layers.pid_pwm, state.pwm, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(layers.pid_error, state.error, rtol=1e-12, atol=1e-12)
    assert (layers.pwm[: n // 2][still[: n // 2]] == 0.0).all()
    assert (layers.pwm[n // 2 :] != 0.0).all()
    assert pid.deactivated(True, 0.0, 0.0) and not pid.deactivated(False, 0.0, 0.0)


def test_pwm_jitter_and_bridge_voltage_match_the_reference() -> None:
    rng = np.random.default_rng(12)
    n = 5
    p = _params(ramp_step=1e9)
    assert p["pwm_sigma"][0] == SPEC.noise.pwm_sigma > 0
    layers, wheel = _period_inputs(n, rng, p)
    layers.pid_pwm[0] = 254.9  # the jitter may push past full scale: the bridge clips
    quiet, quiet_wheel = _period_inputs(n, np.random.default_rng(12), _params(ramp_step=1e9, pwm_sigma=0.0))
    quiet.pid_pwm[0] = 254.9
    noise = rng.standard_normal((2, 1, n, 3))
    control_period(layers.wheels, layers.robots, wheel, noise, p, 1)
    control_period(quiet.wheels, quiet.robots, quiet_wheel, noise, quiet.params, 1)
    want = reference.pwm_jitter(quiet.pwm, noise[1, 0], SPEC.noise.pwm_sigma)
    np.testing.assert_array_equal(layers.pwm, want)
    np.testing.assert_allclose(wheel["duty"], reference.duty(want, SPEC.motor), rtol=1e-12, atol=1e-12)
    assert driver.duty(300.0, 255.0) == 1.0
    assert driver.duty(-127.5, 255.0) == -0.5


def test_kicker_timers_and_firing_match_the_reference() -> None:
    rng = np.random.default_rng(2)
    robots = np.zeros(9, ROBOT_LAYER)
    robots["recharge"] = rng.uniform(0, 1.2, 9)
    robots["pause"] = rng.uniform(0, 0.3, 9)
    robots["recharge"][0] = 0.001
    want = reference.kicker_tick(robots["recharge"].copy(), robots["pause"].copy(), 1 / 150)
    kicker.tick(robots, 1 / 150)
    np.testing.assert_array_equal(robots["recharge"], want[0])
    np.testing.assert_array_equal(robots["pause"], want[1])
    assert robots["recharge"][0] == 0.0
    bank = KickerBank(SPEC.kicker, robots["recharge"], robots["pause"])
    assert bank.ready(0)
    bank.fire(0)
    assert not bank.ready(0)
    assert (robots["recharge"][0], robots["pause"][0]) == reference.kicker_fire(SPEC.kicker)


def test_kick_matches_the_reference() -> None:
    rng = np.random.default_rng(21)
    seat_x = SPEC.seat_x(BallSpec().radius)
    n = 300
    robots = np.zeros(n, ROBOT_LAYER)
    robots["recharge"] = np.where(rng.random(n) < 0.2, 0.5, 0.0)
    bank = KickerBank(SPEC.kicker, robots["recharge"], robots["pause"])
    fired = 0
    for i in range(n):
        pose = np.array([rng.uniform(-3, 3), rng.uniform(-2, 2), rng.uniform(-np.pi, np.pi)])
        velocity = np.array([rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 2)])
        com = rng.normal(0, 0.01, 2)
        seat = pose[:2] + seat_x * np.array([np.cos(pose[2]), np.sin(pose[2])])
        ball = seat + rng.uniform(-0.04, 0.04, 2)
        power = float(rng.uniform(0, 1))
        want = reference.kick(bank.ready(i), power, pose, velocity, com, ball, seat_x, SPEC.kicker)
        got = bank.kick(i, power, pose=pose, velocity=velocity, com=com, ball=ball, seat_x=seat_x)
        if want is None:
            assert got is None
            continue
        assert got == pytest.approx(want, rel=1e-12, abs=1e-12)
        assert (robots["recharge"][i], robots["pause"][i]) == reference.kicker_fire(SPEC.kicker)
        fired += 1
    assert 50 < fired < n - 50


# -- physics: motor, traction, rollers, slip jitter, ball rolling --------------------------------


def _torque_args(spec: RobotSpec, rng: np.random.Generator, size: int) -> tuple[np.ndarray, ...]:
    pwm = rng.uniform(-400, 400, size)
    omega = rng.normal(0, 25, size)
    k = spec.motor.back_emf_constant * rng.uniform(0.95, 1.05, size)
    resistance = spec.motor.resistance * rng.uniform(0.95, 1.05, size)
    extra = rng.uniform(0, 0.1, size)
    return pwm, omega, k, resistance, extra


def test_motor_torque_matches_the_reference() -> None:
    rng = np.random.default_rng(1)
    m = dataclasses.replace(SPEC.motor, current_limit=12.0)
    pwm, omega, k, resistance, extra = _torque_args(SPEC, rng, 300)
    want = reference.motor_torque(pwm, omega, k, resistance, m, extra)
    volts = reference.volts(pwm, m)
    got = [
        motor.torque(v, w, kk, 1 / r, m.current_limit, m.friction_torque + e, m.viscous_friction, 1 / 0.5)
        for v, w, kk, r, e in zip(volts, omega, k, resistance, extra, strict=True)
    ]
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
    amps = [motor.current(v, w, kk, 1 / r, m.current_limit) for v, w, kk, r in zip(volts, omega, k, resistance, strict=True)]
    np.testing.assert_allclose(amps, reference.motor_current(pwm, omega, k, resistance, m), rtol=1e-12, atol=1e-12)


def test_battery_drain_matches_the_reference() -> None:
    rng = np.random.default_rng(13)
    n = 40
    spec = dataclasses.replace(SPEC, battery=dataclasses.replace(SPEC.battery, capacity=0.01))  # drains visibly
    p = _params(spec)
    pack = batteries.build(spec.battery, n)
    pack["level"] = np.concatenate([rng.uniform(0, 100, n - 3), [0.0, 100.0, 0.001]])
    pack["current"] = rng.uniform(0, 60, n)
    level, volts = reference.battery_step(pack["level"].copy(), pack["current"].copy(), spec.battery, 1 / 300)
    batteries.drain(pack, p[0])
    np.testing.assert_allclose(pack["level"], level, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(pack["volts"], volts, rtol=1e-12, atol=1e-12)
    assert pack["level"].min() == 0.0
    assert spec.battery.open_circuit_voltage(100.0) == pytest.approx(25.2)
    assert spec.battery.open_circuit_voltage(0.0) == pytest.approx(6 * 3.27)
    fresh = batteries.build(spec.battery, 2)
    assert (fresh["level"] == 100.0).all() and fresh["volts"] == pytest.approx(25.2)


def test_traction_and_roller_drag_match_the_reference() -> None:
    rng = np.random.default_rng(4)
    size = 300
    w = SPEC.wheel
    torque, omega = rng.normal(0, 3, size), rng.normal(0, 30, size)
    ground, lateral = rng.normal(0, 3, size), rng.normal(0, 0.1, size)
    limit, load = rng.uniform(0, 80, size), rng.uniform(40, 90, size)
    dt = 1 / 300
    want = reference.drive_force(torque, omega, ground, limit, w.radius, w.inertia, w.slip_speed, dt)
    got = [
        traction.drive_force(t, om, g, lim, w.radius, w.slip_speed, dt / w.inertia)
        for t, om, g, lim in zip(torque, omega, ground, limit, strict=True)
    ]
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
    drag = [traction.roller_drag(v, n, w.roller_drag, 1 / 0.05) for v, n in zip(lateral, load, strict=True)]
    np.testing.assert_allclose(drag, reference.roller_drag(lateral, load, w.roller_drag), rtol=1e-12, atol=1e-15)


def test_slip_jitter_matches_the_reference() -> None:
    rng = np.random.default_rng(7)
    wheel = np.zeros((6, 3), WHEEL)
    wheel["friction"] = rng.uniform(40, 80, (6, 3))
    z = rng.standard_normal((6, 3)) * 10  # some beyond the clip on both sides
    slip_jitter(wheel, z, 0.05)
    np.testing.assert_array_equal(wheel["limit"], reference.slip_limit(wheel["friction"], z, 0.05))


def test_wheels_step_matches_the_reference_functions() -> None:
    rng = np.random.default_rng(11)
    spec = SPEC
    n = 7
    kin = Kinematics.from_spec(spec.wheel)
    com = rng.normal(0.0, 0.01, size=(n, 2))
    pose = np.column_stack([rng.uniform(-5, 5, n), rng.uniform(-3, 3, n), rng.uniform(-np.pi, np.pi, n)])
    velocity = np.column_stack([rng.normal(0, 1.5, n), rng.normal(0, 1.5, n), rng.normal(0, 2, n)])
    omega = rng.normal(0, 20, size=(n, 3))
    omega[0] = 0.0  # at rest: the direction the bridge drives picks the constant
    pwm = rng.uniform(-255, 255, size=(n, 3))
    k_forward = np.full((n, 3), spec.motor.back_emf_constant) * rng.uniform(0.95, 1.05, (n, 3))
    k_backward = k_forward * rng.uniform(0.97, 1.03, (n, 3))
    resistance = np.full((n, 3), spec.motor.resistance) * rng.uniform(0.95, 1.05, (n, 3))
    load = rng.uniform(50, 90, size=(n, 3))
    limit = spec.wheel.friction_coefficient * load
    radius = spec.wheel.radius * rng.uniform(0.99, 1.01, (n, 3))
    rolling_torque = spec.wheel.rolling_resistance * load * radius
    supply = rng.uniform(19.0, 25.2, n)
    dt = 1 / 300

    forward = (omega > 0) | ((omega == 0) & (pwm >= 0))
    k = np.where(forward, k_forward, k_backward)
    torque_ref = reference.motor_torque(pwm, omega, k, resistance, spec.motor, rolling_torque, supply[:, None])
    amps = reference.motor_current(pwm, omega, k, resistance, spec.motor, supply[:, None])
    drawn = np.maximum(0.0, (reference.duty(pwm, spec.motor) * amps).sum(axis=1))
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
    f_ref = reference.drive_force(torque_ref, omega, ground, limit, radius, w.inertia, w.slip_speed, dt)
    omega_ref = omega + (torque_ref - f_ref * radius) * dt / w.inertia
    side = reference.roller_drag(lateral, load, w.roller_drag)
    fx, fy = f_ref * dx + side * dy, f_ref * dy - side * dx

    wheel = build_wheels(
        positions=kin.positions, directions=kin.directions, com=com, back_emf=k_forward, resistance=resistance,
        coulomb=spec.motor.friction_torque + rolling_torque, friction=limit, load=load, radius=radius,
        back_emf_reverse=k_backward,
    )
    wheel["omega"] = omega
    wheel["duty"] = reference.duty(pwm, spec.motor)
    pack = batteries.build(spec.battery, n)
    pack["volts"] = supply
    force, torque = np.zeros((n, 2)), np.zeros(n)
    wheels(pose, velocity, wheel, pack, _params()[0], False, force, torque)
    np.testing.assert_allclose(wheel["volts"], reference.volts(pwm, spec.motor, supply[:, None]), rtol=1e-12)
    np.testing.assert_allclose(pack["current"], drawn, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(wheel["omega"], omega_ref, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(wheel["angle"], omega_ref * dt, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(force[:, 0], fx.sum(axis=1), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(force[:, 1], fy.sum(axis=1), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(torque, (rx * fy - ry * fx).sum(axis=1), rtol=1e-10, atol=1e-10)


def test_ball_rolling_matches_the_reference() -> None:
    rng = np.random.default_rng(9)
    velocity = np.vstack([rng.normal(0, 2, (20, 2)), rng.normal(0, 0.005, (10, 2)), np.zeros((1, 2))])
    ball = BallSpec()
    roll, drag = ball.rolling_resistance * ball.mass * 9.81, ball.mass * ball.drag
    force = np.zeros_like(velocity)
    rolling.ball_rolling(velocity, roll, drag, force)
    np.testing.assert_allclose(force, reference.ball_rolling(velocity, roll, drag), rtol=1e-12, atol=1e-15)
    assert (force[-1] == 0.0).all()


# -- ball handler ---------------------------------------------------------------------------------


def test_handler_force_and_ir_match_the_reference() -> None:
    rng = np.random.default_rng(13)
    n = 200
    p = _params()
    seat_x = float(p["seat_x"][0])
    pose = np.column_stack([rng.uniform(-3, 3, n), rng.uniform(-2, 2, n), rng.uniform(-np.pi, np.pi, n)])
    velocity = np.column_stack([rng.normal(0, 1, n), rng.normal(0, 1, n), rng.normal(0, 2, n)])
    com = rng.normal(0.0, 0.01, (n, 2))
    c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    local = np.column_stack([rng.uniform(-0.06, 0.08, n), rng.uniform(-0.08, 0.08, n)])  # around the seat
    balls = pose[:, :2] + np.column_stack(
        [c * (seat_x + local[:, 0]) - s * local[:, 1], s * (seat_x + local[:, 0]) + c * local[:, 1]]
    )
    ball_velocity = rng.normal(0, 1, (n, 2))
    robots = np.zeros(n, ROBOT_LAYER)
    robots["handler_on"] = rng.random(n) < 0.8
    robots["pause"] = np.where(rng.random(n) < 0.1, 0.1, 0.0)
    robot_force, robot_torque, ball_force = np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2))
    handler.pull(
        pose, velocity, com, balls, ball_velocity, np.arange(n), robots, p[0], robot_force, robot_torque, ball_force
    )
    pulled = 0
    for i in range(n):
        on = bool(robots["handler_on"][i] and robots["pause"][i] <= 0.0)
        sees, on_ball, on_robot, torque = reference.handler_force(
            pose[i], velocity[i], com[i], balls[i], ball_velocity[i], seat_x, SPEC.handler, on
        )
        assert bool(robots["ir"][i]) == sees
        np.testing.assert_allclose(ball_force[i], on_ball, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(robot_force[i], on_robot, rtol=1e-12, atol=1e-12)
        assert robot_torque[i] == pytest.approx(torque, rel=1e-12, abs=1e-12)
        pulled += bool(np.any(on_ball))
    assert 30 < pulled < n - 30
    assert robots["ir"].any()
