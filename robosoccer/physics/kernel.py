"""The physics step's arithmetic for every robot at once, compiled with numba.

Same model as the documented reference functions — `robosoccer.robot.motor.torque`,
`robosoccer.physics.traction.drive_force` / `roller_drag` and `robosoccer.robot.handler` —
written as one loop so that a step costs a few microseconds for 10 or 22 robots instead of a
hundred small numpy calls (tests check the two agree). No allocation: every output array is
passed in. numba (a well-kept LLVM JIT for numpy code) is used rather than hand-written C: it
compiles this module on first use and caches the result on disk.

Frames: world frame for poses, velocities and forces; body frame for the constant contact
offsets (``contact_x/y``, relative to the centre of mass) and drive directions (``drive_x/y``),
each (n, 3).

`physics_step` and `control_period` are what `robosoccer.simulation.Simulation` calls: one
compiled call per physics step and per control period (or `decision`, one call for a whole
decision period, chipmunk included), reading pymunk's bulk body array and
filling its bulk force array directly. Their many inputs travel packed — per-wheel blocks
(rows named by the ``W_*`` and ``S_*`` constants below) and one scalar vector (``P_*``) — since
each argument of a compiled call costs ~50 ns to dispatch.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

from robosoccer.physics import native

Array = NDArray[np.float64]


@numba.njit(cache=True)
def wheels(
    pose: Array,
    velocity: Array,
    contact_x: Array,
    contact_y: Array,
    drive_x: Array,
    drive_y: Array,
    omega: Array,
    wheel_angle: Array,
    volts: Array,
    k: Array,
    inv_resistance: Array,
    current_limit: float,
    coulomb: Array,
    viscous: float,
    inv_speed_scale: float,
    limit: Array,
    load: Array,
    roller_drag: float,
    inv_roller_scale: float,
    wheel_radius: float,
    inertia: float,
    slip_speed: float,
    dt: float,
    force_out: Array,
    torque_out: Array,
) -> None:
    """Motors, stick/slip traction and roller drag of every wheel for one step of ``dt`` s.

    Updates ``omega`` (rad/s) and ``wheel_angle`` (rad) in place; writes each chassis's net
    world-frame force (N, at the COM) to ``force_out`` and torque (N·m) to ``torque_out``.
    """
    n = pose.shape[0]
    gain_scale = dt / inertia
    for i in range(n):
        c = math.cos(pose[i, 2])
        s = math.sin(pose[i, 2])
        vx0 = velocity[i, 0]
        vy0 = velocity[i, 1]
        w = velocity[i, 2]
        fx_sum = 0.0
        fy_sum = 0.0
        torque_sum = 0.0
        for j in range(3):
            rx = c * contact_x[i, j] - s * contact_y[i, j]
            ry = s * contact_x[i, j] + c * contact_y[i, j]
            dx = c * drive_x[i, j] - s * drive_y[i, j]
            dy = s * drive_x[i, j] + c * drive_y[i, j]
            vx = vx0 - w * ry
            vy = vy0 + w * rx
            ground = vx * dx + vy * dy
            lateral = vx * dy - vy * dx
            om = omega[i, j]
            current = (volts[i, j] - k[i, j] * om) * inv_resistance[i, j]
            current = min(max(current, -current_limit), current_limit)
            motor = k[i, j] * current - coulomb[i, j] * math.tanh(om * inv_speed_scale) - viscous * om
            cap = limit[i, j]
            t = math.tanh((om * wheel_radius - ground) / slip_speed)
            gain = cap * (1.0 - t * t) / slip_speed * gain_scale
            traction = (cap * t + gain * motor * wheel_radius) / (1.0 + gain * wheel_radius * wheel_radius)
            om += (motor - traction * wheel_radius) * gain_scale
            omega[i, j] = om
            wheel_angle[i, j] += om * dt
            side = -roller_drag * load[i, j] * min(max(lateral * inv_roller_scale, -1.0), 1.0)
            fx = traction * dx + side * dy
            fy = traction * dy - side * dx
            fx_sum += fx
            fy_sum += fy
            torque_sum += rx * fy - ry * fx
        force_out[i, 0] = fx_sum
        force_out[i, 1] = fy_sum
        torque_out[i] = torque_sum


@numba.njit(cache=True)
def ball_rolling(ball_velocity: Array, roll_force: float, drag: float, force_out: Array) -> None:
    """Rolling resistance (``roll_force`` N, smoothed below 2 cm/s) and drag (``drag`` N·s/m)."""
    for b in range(ball_velocity.shape[0]):
        vx = ball_velocity[b, 0]
        vy = ball_velocity[b, 1]
        speed = math.hypot(vx, vy)
        scale = drag + roll_force * min(speed * 50.0, 1.0) / max(speed, 1e-12)
        force_out[b, 0] = -vx * scale
        force_out[b, 1] = -vy * scale


@numba.njit(cache=True)
def handler(
    pose: Array,
    velocity: Array,
    com: Array,
    ball_position: Array,
    ball_velocity: Array,
    ball_of: NDArray[np.int64],
    on: NDArray[np.bool_],
    seat_x: float,
    reach: float,
    half_mouth: float,
    ir_range: float,
    stiffness: float,
    damping: float,
    capture_force: float,
    hold_force: float,
    ir_out: NDArray[np.bool_],
    robot_force: Array,
    robot_torque: Array,
    ball_force: Array,
) -> None:
    """Ball handlers (see `robosoccer.robot.handler`): set ``ir_out`` and add the pull on each
    ball and its reaction on the chassis. ``on``: handler running and not paused by a kick."""
    for i in range(pose.shape[0]):
        c = math.cos(pose[i, 2])
        s = math.sin(pose[i, 2])
        b = ball_of[i]
        sx = pose[i, 0] + seat_x * c
        sy = pose[i, 1] + seat_x * s
        ox = ball_position[b, 0] - sx
        oy = ball_position[b, 1] - sy
        distance = math.hypot(ox, oy)
        ir_out[i] = distance < ir_range
        if not on[i] or distance >= reach:
            continue
        along = ox * c + oy * s
        across = -ox * s + oy * c
        if along <= -0.03 or abs(across) >= half_mouth:
            continue
        rx = sx - (pose[i, 0] + c * com[i, 0] - s * com[i, 1])
        ry = sy - (pose[i, 1] + s * com[i, 0] + c * com[i, 1])
        w = velocity[i, 2]
        fx = -stiffness * ox - damping * (ball_velocity[b, 0] - (velocity[i, 0] - w * ry))
        fy = -stiffness * oy - damping * (ball_velocity[b, 1] - (velocity[i, 1] + w * rx))
        cap = hold_force if ir_out[i] else capture_force
        norm = math.hypot(fx, fy)
        if norm > cap:
            fx *= cap / norm
            fy *= cap / norm
        ball_force[b, 0] += fx
        ball_force[b, 1] += fy
        robot_force[i, 0] -= fx
        robot_force[i, 1] -= fy
        robot_torque[i] -= rx * fy - ry * fx


@numba.njit(cache=True)
def control(
    wheel_angle: Array,
    counts: Array,
    measured_rpm: Array,
    closed_loop: NDArray[np.bool_],
    target: Array,
    setpoint: Array,
    stopping: NDArray[np.bool_],
    bench: NDArray[np.bool_],
    pid_pwm: Array,
    pid_error: Array,
    pid_integral: Array,
    per_rev: float,
    period: float,
    ramp_step: float,
    kp: float,
    ki: float,
    kd: float,
    pwm_max: float,
    pwm_out: Array,
) -> None:
    """One control period of every motion layer (see `robosoccer.simulation.Simulation`):
    encoder speeds (`robosoccer.robot.encoder`), the set-point ramp, the incremental PID
    (`robosoccer.robot.pid`), open-loop wheels and state 0's deactivation. In place."""
    counts_per_rad = per_rev / (2.0 * math.pi)
    rpm_per_count = 60.0 / (per_rev * period)
    for i in range(wheel_angle.shape[0]):
        largest = 0.0
        for j in range(3):
            new = math.floor(wheel_angle[i, j] * counts_per_rad)
            measured_rpm[i, j] = (new - counts[i, j]) * rpm_per_count
            counts[i, j] = new
            goal = target[i, j] if closed_loop[i, j] else 0.0
            largest = max(largest, abs(goal - setpoint[i, j]))
        scale = 1.0 if stopping[i] or bench[i] else min(1.0, ramp_step / max(largest, 1e-12))
        for j in range(3):
            goal = target[i, j] if closed_loop[i, j] else 0.0
            setpoint[i, j] += (goal - setpoint[i, j]) * scale
            if not closed_loop[i, j]:
                pid_pwm[i, j] = 0.0
                pid_error[i, j] = 0.0
                pid_integral[i, j] += setpoint[i, j] * period
                pwm_out[i, j] = target[i, j]
                continue
            error = setpoint[i, j] - measured_rpm[i, j]
            pid_integral[i, j] += error * period
            out = pid_pwm[i, j] + kp * error + ki * pid_integral[i, j] * period + kd * (error - pid_error[i, j])
            out = min(max(out, -pwm_max), pwm_max)
            pid_pwm[i, j] = out
            pid_error[i, j] = error
            if stopping[i] and setpoint[i, j] == 0.0 and measured_rpm[i, j] == 0.0:
                out = 0.0
                pid_pwm[i, j] = 0.0
                pid_error[i, j] = 0.0
            pwm_out[i, j] = out


# Rows of the per-wheel constant block ``wheel_const`` (rows, n, 3).
W_CONTACT_X, W_CONTACT_Y, W_DRIVE_X, W_DRIVE_Y, W_BACK_EMF, W_INV_RESISTANCE, W_COULOMB, W_FRICTION, W_LOAD = range(9)
WHEEL_CONST_ROWS = 9
# Rows of the per-wheel state block ``wheel_state`` (rows, n, 3).
S_OMEGA, S_ANGLE, S_VOLTS, S_LIMIT = range(4)
WHEEL_STATE_ROWS = 4
# Entries of the scalar vector ``params`` (SI units; see `robosoccer.simulation.Simulation`).
(
    P_CURRENT_LIMIT, P_VISCOUS, P_INV_SPEED_SCALE, P_ROLLER_DRAG, P_INV_ROLLER_SCALE, P_WHEEL_RADIUS,
    P_WHEEL_INERTIA, P_SLIP_SPEED, P_PHYSICS_DT, P_BALL_ROLL, P_BALL_DRAG, P_SEAT_X, P_REACH, P_HALF_MOUTH,
    P_IR_RANGE, P_STIFFNESS, P_DAMPING, P_CAPTURE_FORCE, P_HOLD_FORCE, P_SLIP_SIGMA,
    P_CONTROL_DT, P_RAMP_STEP, P_KP, P_KI, P_KD, P_PWM_MAX, P_VOLTS_PER_PWM, P_PWM_SIGMA, P_PER_REV,
) = range(29)
PARAMS = 29


@numba.njit(cache=True)
def unpack(
    data: Array, fields: NDArray[np.int64], robot_rows: NDArray[np.int64], ball_rows: NDArray[np.int64],
    pose: Array, velocity: Array, ball_position: Array, ball_velocity: Array,
) -> None:
    """Copy robot poses/velocities and ball positions/velocities out of pymunk's bulk body
    array ``data`` (rows of `robosoccer.physics.world.World.fetch`; ``fields``: columns of x,
    angle, vx, ω)."""
    x, a, v, w = fields[0], fields[1], fields[2], fields[3]
    for i in range(robot_rows.shape[0]):
        r = robot_rows[i]
        pose[i, 0] = data[r, x]
        pose[i, 1] = data[r, x + 1]
        pose[i, 2] = data[r, a]
        velocity[i, 0] = data[r, v]
        velocity[i, 1] = data[r, v + 1]
        velocity[i, 2] = data[r, w]
    for b in range(ball_rows.shape[0]):
        r = ball_rows[b]
        ball_position[b, 0] = data[r, x]
        ball_position[b, 1] = data[r, x + 1]
        ball_velocity[b, 0] = data[r, v]
        ball_velocity[b, 1] = data[r, v + 1]


@numba.njit(cache=True)
def physics_step(
    data: Array,
    bulk_rows: NDArray[np.int64],
    read_fields: NDArray[np.int64],
    write_fields: NDArray[np.int64],
    records: Array,
    pose: Array,
    velocity: Array,
    ball_position: Array,
    ball_velocity: Array,
    wheel_const: Array,
    wheel_state: Array,
    noise: NDArray[np.float64],
    params: Array,
    com: Array,
    ball_of: NDArray[np.int64],
    handler_on: NDArray[np.bool_],
    handler_pause: Array,
    handler_active: NDArray[np.bool_],
    ir_out: NDArray[np.bool_],
    robot_force: Array,
    robot_torque: Array,
    ball_force: Array,
    period: int,
    noise_row: int,
) -> None:
    """One physics step's arithmetic: read the bodies, the wheels (`wheels`), the balls'
    rolling resistance (`ball_rolling`), the handlers (`handler`), and the net forces into
    pymunk's bulk force array ``records``.

    ``bulk_rows``: pymunk rows of the robots, then of the balls. ``noise[period, noise_row]``:
    standard normals (n, 3) that jitter each wheel's friction limit by ``1 + P_SLIP_SIGMA · z``
    clipped to [0.2, 2] (not read when the sigma is 0). ``handler_pause``: seconds until a kicker lets
    its handler pull again (s; the handler runs when on and the pause is over);
    ``handler_active`` is scratch for that. Nothing is allocated.
    """
    n = pose.shape[0]
    robot_rows = bulk_rows[:n]
    ball_rows = bulk_rows[n:]
    unpack(data, read_fields, robot_rows, ball_rows, pose, velocity, ball_position, ball_velocity)
    p = params
    friction = wheel_const[W_FRICTION]
    limit = wheel_state[S_LIMIT]
    sigma = p[P_SLIP_SIGMA]
    if sigma > 0.0:
        slip_noise = noise[period, noise_row]
        for i in range(n):
            for j in range(3):
                jitter = min(max(slip_noise[i, j] * sigma + 1.0, 0.2), 2.0)
                limit[i, j] = friction[i, j] * jitter
    else:
        limit = friction
    wheels(
        pose, velocity, wheel_const[W_CONTACT_X], wheel_const[W_CONTACT_Y], wheel_const[W_DRIVE_X],
        wheel_const[W_DRIVE_Y], wheel_state[S_OMEGA], wheel_state[S_ANGLE], wheel_state[S_VOLTS],
        wheel_const[W_BACK_EMF], wheel_const[W_INV_RESISTANCE], p[P_CURRENT_LIMIT], wheel_const[W_COULOMB],
        p[P_VISCOUS], p[P_INV_SPEED_SCALE], limit, wheel_const[W_LOAD], p[P_ROLLER_DRAG], p[P_INV_ROLLER_SCALE],
        p[P_WHEEL_RADIUS], p[P_WHEEL_INERTIA], p[P_SLIP_SPEED], p[P_PHYSICS_DT], robot_force, robot_torque,
    )
    ball_rolling(ball_velocity, p[P_BALL_ROLL], p[P_BALL_DRAG], ball_force)
    for i in range(n):
        handler_active[i] = handler_on[i] and handler_pause[i] <= 0.0
    handler(
        pose, velocity, com, ball_position, ball_velocity, ball_of, handler_active, p[P_SEAT_X], p[P_REACH],
        p[P_HALF_MOUTH], p[P_IR_RANGE], p[P_STIFFNESS], p[P_DAMPING], p[P_CAPTURE_FORCE], p[P_HOLD_FORCE],
        ir_out, robot_force, robot_torque, ball_force,
    )
    f, t = write_fields[0], write_fields[1]
    for i in range(n):
        r = robot_rows[i]
        records[r, f] = robot_force[i, 0]
        records[r, f + 1] = robot_force[i, 1]
        records[r, t] = robot_torque[i]
    for b in range(ball_rows.shape[0]):
        r = ball_rows[b]
        records[r, f] = ball_force[b, 0]
        records[r, f + 1] = ball_force[b, 1]


@numba.njit(cache=True)
def control_period(
    wheel_state: Array,
    counts: Array,
    measured_rpm: Array,
    closed_loop: NDArray[np.bool_],
    target: Array,
    setpoint: Array,
    stopping: NDArray[np.bool_],
    bench: NDArray[np.bool_],
    pid_pwm: Array,
    pid_error: Array,
    pid_integral: Array,
    noise: NDArray[np.float64],
    params: Array,
    pwm_out: Array,
    recharge: Array,
    pause: Array,
    period: int,
    noise_row: int,
) -> None:
    """One control period: `control`, then PWM noise (``P_PWM_SIGMA`` × the standard normals
    ``noise[period, noise_row]``, when the sigma is > 0), the bridge voltage (`robosoccer.robot.motor.volts`)
    into ``wheel_state[S_VOLTS]``, and the kickers' timers (`robosoccer.robot.handler.KickerBank.tick`)."""
    p = params
    control(
        wheel_state[S_ANGLE], counts, measured_rpm, closed_loop, target, setpoint, stopping, bench, pid_pwm,
        pid_error, pid_integral, p[P_PER_REV], p[P_CONTROL_DT], p[P_RAMP_STEP], p[P_KP], p[P_KI], p[P_KD],
        p[P_PWM_MAX], pwm_out,
    )
    sigma = p[P_PWM_SIGMA]
    pwm_max = p[P_PWM_MAX]
    volts = wheel_state[S_VOLTS]
    if sigma > 0.0:
        pwm_noise = noise[period, noise_row]
        for i in range(pwm_out.shape[0]):
            for j in range(3):
                pwm_out[i, j] += pwm_noise[i, j] * sigma
    for i in range(pwm_out.shape[0]):
        for j in range(3):
            volts[i, j] = min(max(pwm_out[i, j], -pwm_max), pwm_max) * p[P_VOLTS_PER_PWM]
    dt = p[P_CONTROL_DT]
    for i in range(recharge.shape[0]):
        recharge[i] = max(recharge[i] - dt, 0.0)
        pause[i] = max(pause[i] - dt, 0.0)


@numba.njit(cache=True)
def decision(
    addresses: NDArray[np.int64],
    controls: int,
    substeps: int,
    pwm_row: int,
    slip_row: int,
    physics_dt: float,
    bulk_state: Array,
    bulk_rows: NDArray[np.int64],
    read_fields: NDArray[np.int64],
    write_fields: NDArray[np.int64],
    records: Array,
    pose: Array,
    velocity: Array,
    ball_position: Array,
    ball_velocity: Array,
    wheel_const: Array,
    wheel_state: Array,
    noise: NDArray[np.float64],
    params: Array,
    com: Array,
    ball_of: NDArray[np.int64],
    handler_on: NDArray[np.bool_],
    handler_pause: Array,
    handler_active: NDArray[np.bool_],
    ir_out: NDArray[np.bool_],
    robot_force: Array,
    robot_torque: Array,
    ball_force: Array,
    counts: Array,
    measured_rpm: Array,
    closed_loop: NDArray[np.bool_],
    target: Array,
    setpoint: Array,
    stopping: NDArray[np.bool_],
    bench: NDArray[np.bool_],
    pid_pwm: Array,
    pid_error: Array,
    pid_integral: Array,
    pwm_out: Array,
    recharge: Array,
) -> None:
    """A whole decision period in one call: ``controls`` × (`control_period`, then
    ``substeps`` × (bulk read, `physics_step`, bulk write, chipmunk step)), calling chipmunk
    through `robosoccer.physics.native` at ``addresses`` (`robosoccer.physics.world.World.native`).
    The same calls in the same order as `robosoccer.simulation.Simulation`'s Python loop, so
    the same numbers bit for bit; kicks are not handled here (the caller falls back to Python
    when a kick is commanded)."""
    a = addresses
    for period in range(controls):
        control_period(
            wheel_state, counts, measured_rpm, closed_loop, target, setpoint, stopping, bench, pid_pwm, pid_error,
            pid_integral, noise, params, pwm_out, recharge, handler_pause, period, pwm_row,
        )
        for substep in range(substeps):
            native.each_body(
                a[native.EACH_BODY], a[native.SPACE], a[native.READ_ITERATOR], a[native.READ_DATA], a[native.READ_COUNT]
            )
            physics_step(
                bulk_state, bulk_rows, read_fields, write_fields, records, pose, velocity, ball_position,
                ball_velocity, wheel_const, wheel_state, noise, params, com, ball_of, handler_on, handler_pause,
                handler_active, ir_out, robot_force, robot_torque, ball_force, period, slip_row + substep,
            )
            native.each_body(
                a[native.EACH_BODY], a[native.SPACE], a[native.WRITE_ITERATOR], a[native.WRITE_DATA],
                a[native.WRITE_COUNT],
            )
            native.space_step(a[native.SPACE_STEP], a[native.SPACE], physics_dt)


# Columns of the command block ``commands`` (n, COMMAND_FIELDS) of `targets`.
C_STATE, C_HEADING, C_SPEED, C_HANDLER, C_KICK = range(5)
COMMAND_FIELDS = 5
# Entries of the motion vector ``motion`` of `targets` (`robosoccer.robot.spec.MotionSpec`).
(
    M_STATE2_HEADING_MIN, M_STATE2_HEADING_MAX, M_STATE2_PWM_MIN, M_STATE2_PWM_MAX, M_STATE3_HEADING_MIN,
    M_STATE3_HEADING_MAX, M_STATE3_SPEED_MIN, M_STATE4_INNER_RATIO, M_STATE4_DEFAULT_SPEED,
) = range(9)
MOTION_FIELDS = 9


@numba.njit(cache=True)
def targets(
    commands: Array,
    motion: Array,
    closed_loop: NDArray[np.bool_],
    target: Array,
    handler_on: NDArray[np.bool_],
    stopping: NDArray[np.bool_],
    kicks: Array,
    bench: NDArray[np.bool_],
) -> None:
    """The five-state motion controller for every robot's command at once: the same wheel
    targets as `robosoccer.robot.motion.targets` (paper eqs. 1–8; tests compare the two), into
    the motion layers' arrays. ``commands``: one row per robot (``C_*`` columns, the handler as
    0/1); ``motion``: the `MotionSpec` numbers (``M_*``)."""
    m = motion
    for i in range(commands.shape[0]):
        state = int(commands[i, C_STATE])
        heading = commands[i, C_HEADING]
        speed = commands[i, C_SPEED]
        handler = commands[i, C_HANDLER] != 0.0
        a = b = c = 0.0
        closed = True
        if state == 1:  # eqs. (1)-(3)
            a = speed * math.cos(math.radians(150.0 - heading))
            b = speed * math.cos(math.radians(30.0 - heading))
            c = speed * math.cos(math.radians(270.0 - heading))
        elif state == 2:  # eq. (4)
            closed = False
            h = abs(heading)
            if h >= m[M_STATE2_HEADING_MIN]:
                span = m[M_STATE2_HEADING_MAX] - m[M_STATE2_HEADING_MIN]
                pwm = (h - m[M_STATE2_HEADING_MIN]) * (m[M_STATE2_PWM_MAX] - m[M_STATE2_PWM_MIN]) / span
                pwm += m[M_STATE2_PWM_MIN]
                a = b = c = -math.copysign(pwm, heading)
        elif state == 3:  # eqs. (5)-(8)
            h = abs(heading)
            if h < m[M_STATE3_HEADING_MIN]:
                slow = speed
            else:
                span = m[M_STATE3_HEADING_MAX] - m[M_STATE3_HEADING_MIN]
                slow = (h - m[M_STATE3_HEADING_MIN]) * (m[M_STATE3_SPEED_MIN] - speed) / span + speed
            if heading > 0:
                a, b = -speed, slow
            else:
                a, b = -slow, speed
        elif state == 4:  # rotation about the held ball
            handler = True
            if heading != 0:
                fast = speed if speed > 0 else m[M_STATE4_DEFAULT_SPEED]
                slow = m[M_STATE4_INNER_RATIO] * fast
                if heading > 0:
                    a, b, c = -slow, 0.0, -fast
                else:
                    a, b, c = 0.0, slow, fast
        for j in range(3):
            closed_loop[i, j] = closed
        target[i, 0] = a
        target[i, 1] = b
        target[i, 2] = c
        handler_on[i] = handler
        stopping[i] = state == 0
        kicks[i] = commands[i, C_KICK]
        bench[i] = False
