"""`Simulation`: the motion layers of many robots and the floor they drive on.

Owns the pymunk `World`, every robot's motion layer (five-state controller, encoders, wheel
PIDs, motors, ball handler, kicker) and the balls. Time advances in fixed phases:

    control period (control_hz):  encoders → motion controller → PID → PWM (+ kicker)
        physics step (physics_hz, `RatesSpec.substeps` per period):
            read bodies → motors → traction (stick/slip) → rollers → handler → ball rolling
            → write net forces → pymunk step

All per-wheel arithmetic is on (n_robots, 3) arrays. Randomness comes only from the generator
handed in; with `NoiseSpec.enabled` false nothing is drawn and runs repeat exactly.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robosoccer.ball import BallSpec
from robosoccer.command import STOP, Command
from robosoccer.physics import kernel, traction
from robosoccer.physics.world import Bulk, World
from robosoccer.rates import RatesSpec
from robosoccer.robot import encoder, handler, motor, pid
from robosoccer.robot.kinematics import Kinematics
from robosoccer.robot.motion import WheelTargets, targets
from robosoccer.robot.spec import RobotSpec
from robosoccer.units import GRAVITY, RAD_S_TO_RPM

Array = NDArray[np.float64]

def _packed(size: int, *entries: tuple[int, float]) -> Array:
    """A vector of ``size`` numbers for the compiled code, ``entries`` = (index, value)."""
    vector = np.zeros(size)
    for index, value in entries:
        vector[index] = value
    return vector


KICK_CLOSING_SPEED = 30.0
"""Fastest a ball and a kicker's seat close on each other, m/s (kicks reach ~8 m/s, robots
~3.2 m/s): farther apart than this covers in a decision period, a kick cannot fire in it."""


@dataclass(frozen=True, slots=True)
class RobotPlacement:
    """Where a robot starts: world metres and radians CCW."""

    x: float
    y: float
    angle: float = 0.0


class Simulation:
    """Robots (all of one `RobotSpec`) and balls on a floor, stepped at fixed rates.

    ``ball_of[i]`` names the ball robot i's handler and kicker act on (one shared ball in a
    match; one ball per robot in a batch of drills).
    """

    def __init__(
        self,
        spec: RobotSpec,
        placements: Sequence[RobotPlacement],
        rng: np.random.Generator,
        *,
        ball_spec: BallSpec | None = None,
        balls: Sequence[tuple[float, float]] = ((0.0, 0.0),),
        ball_of: Sequence[int] | None = None,
        rates: RatesSpec | None = None,
        walls: Sequence[tuple[tuple[float, float], tuple[float, float]]] = (),
        posts: Sequence[tuple[float, float, float]] = (),
        on_stand: Sequence[bool] | None = None,
    ) -> None:
        self.spec = spec
        self.ball_spec = ball_spec or BallSpec()
        self.rates = rates or RatesSpec()
        self.rng = rng
        n = len(placements)
        self.n = n
        self.kinematics = Kinematics.from_spec(spec.wheel)
        noise = spec.noise
        noisy = noise.enabled
        com = np.tile(np.asarray(spec.com_offset, dtype=float), (n, 1))
        if noisy and noise.com_offset_sigma > 0:
            com = com + rng.normal(0.0, noise.com_offset_sigma, size=(n, 2))
            limit = spec.wheel.placement_radius / 2 * 0.9
            norm = np.maximum(np.hypot(com[:, 0], com[:, 1]) / limit, 1.0)
            com = com / norm[:, None]
        self.world = World()
        for i, place in enumerate(placements):
            self.world.add_robot(spec, (float(com[i, 0]), float(com[i, 1])), (place.x, place.y), place.angle)
        for position in balls:
            self.world.add_ball(self.ball_spec, position)
        if walls:
            self.world.add_walls(walls)
        if posts:
            self.world.add_posts(posts)
        self.ball_of = np.asarray(ball_of if ball_of is not None else [0] * n, dtype=np.int64)
        if n and (self.ball_of.min() < 0 or self.ball_of.max() >= len(balls)):
            raise ValueError("ball_of names a ball that does not exist")

        m = spec.motor
        shape = (n, 3)
        k = np.full(shape, m.back_emf_constant)
        self.resistance = np.full(shape, m.resistance)
        mu = np.full(shape, spec.wheel.friction_coefficient)
        if noisy:
            k *= 1.0 + rng.normal(0.0, noise.motor_sigma, size=shape)
            self.resistance *= 1.0 + rng.normal(0.0, noise.motor_sigma, size=shape)
            mu *= np.clip(1.0 + rng.normal(0.0, noise.wheel_friction_sigma, size=shape), 0.5, 1.5)
        load = traction.wheel_loads(self.kinematics.positions, com, spec.mass * GRAVITY)
        friction_limit = mu * load
        if on_stand is not None:
            # A robot on a stand: wheels turn in the air, nothing touches the floor.
            friction_limit[np.asarray(on_stand, dtype=bool)] = 0.0
        self.rolling_torque = spec.wheel.rolling_resistance * load * spec.wheel.radius
        self.com = com
        self._motor_limits = motor.Limits.from_spec(m, self.rolling_torque)
        positions = self.kinematics.positions
        directions = self.kinematics.directions
        # Per-wheel constants, packed for the compiled step (rows: `kernel.W_*`); the named
        # attributes below are views into the block.
        wc = np.zeros((kernel.WHEEL_CONST_ROWS, *shape))
        wc[kernel.W_CONTACT_X] = positions[:, 0] - com[:, 0:1]
        wc[kernel.W_CONTACT_Y] = positions[:, 1] - com[:, 1:2]
        wc[kernel.W_DRIVE_X] = directions[:, 0]
        wc[kernel.W_DRIVE_Y] = directions[:, 1]
        wc[kernel.W_BACK_EMF] = k
        wc[kernel.W_INV_RESISTANCE] = 1.0 / self.resistance
        wc[kernel.W_COULOMB] = self._motor_limits.coulomb
        wc[kernel.W_FRICTION] = friction_limit
        wc[kernel.W_LOAD] = load
        self._wheel_const = wc
        self.k: Array = wc[kernel.W_BACK_EMF]
        """Back-EMF (= torque) constants, V·s/rad, (n, 3)."""
        self.load: Array = wc[kernel.W_LOAD]
        """Normal load on each wheel, N, (n, 3)."""
        self.friction_limit: Array = wc[kernel.W_FRICTION]
        """Largest traction force each wheel can get from the floor, N, (n, 3)."""
        # Per-wheel state the physics step evolves (rows: `kernel.S_*`).
        ws = np.zeros((kernel.WHEEL_STATE_ROWS, *shape))
        self._wheel_state = ws
        self.omega: Array = ws[kernel.S_OMEGA]
        """Wheel speeds, rad/s, (n, 3)."""
        self.wheel_angle: Array = ws[kernel.S_ANGLE]
        """Wheel angles since the start, rad, (n, 3)."""
        self._volts: Array = ws[kernel.S_VOLTS]
        self._slip_sigma = noise.slip_sigma if noisy else 0.0
        self._pwm_sigma = noise.pwm_sigma if noisy else 0.0
        # Standard normals, (control period of the decision, row, n, 3), drawn in one call per
        # decision (or per lone control period) in the order the model uses them: each period's
        # PWM noise, then each of its physics substeps' slip jitter (rows only for what is on).
        self._substeps = substeps = self.rates.substeps
        pwm_rows = 1 if self._pwm_sigma > 0 else 0
        self._pwm_row = 0
        self._slip_row = pwm_rows
        rows = pwm_rows + (substeps if self._slip_sigma > 0 else 0)
        self._noise = np.zeros((self.rates.controls_per_decision, rows, *shape))

        self.counts = np.zeros(shape)
        self.measured_rpm = np.zeros(shape)
        self.pwm = np.zeros(shape)
        self.pid = pid.PidState.zeros(shape)
        self.closed_loop = np.ones(shape, dtype=bool)
        self.target = np.zeros(shape)
        self.setpoint = np.zeros(shape)
        self.handler_on = np.zeros(n, dtype=bool)
        self.commands: list[Command] = [STOP] * n
        self._bench = np.zeros(n, dtype=bool)
        self._stopping = np.ones(n, dtype=bool)
        self._kicks = np.zeros(n)
        self._kicking = False
        self.per_rev = encoder.counts_per_rev(spec.encoder, m.gear_ratio)
        self.kicker = handler.KickerBank(n, spec.kicker)
        self.ir = np.zeros(n, dtype=bool)
        self._handler_active = np.zeros(n, dtype=bool)
        self._seat_x = spec.seat_x(self.ball_spec.radius)

        self.pose = np.zeros((n, 3))
        self.velocity = np.zeros((n, 3))
        nb = len(balls)
        self.ball_position = np.zeros((nb, 2))
        self.ball_velocity = np.zeros((nb, 2))
        self._robot_force = np.zeros((n, 2))
        self._robot_torque = np.zeros(n)
        self._ball_force = np.zeros((nb, 2))
        self.steps = 0
        self._physics_dt = 1.0 / self.rates.physics_hz
        self._control_dt = 1.0 / self.rates.control_hz
        self._params = self._pack_params()
        motion = spec.motion
        self._motion = _packed(
            kernel.MOTION_FIELDS,
            (kernel.M_STATE2_HEADING_MIN, motion.state2_heading_min_deg),
            (kernel.M_STATE2_HEADING_MAX, motion.state2_heading_max_deg),
            (kernel.M_STATE2_PWM_MIN, motion.state2_pwm_min),
            (kernel.M_STATE2_PWM_MAX, motion.state2_pwm_max),
            (kernel.M_STATE3_HEADING_MIN, motion.state3_heading_min_deg),
            (kernel.M_STATE3_HEADING_MAX, motion.state3_heading_max_deg),
            (kernel.M_STATE3_SPEED_MIN, motion.state3_speed_min_rpm),
            (kernel.M_STATE4_INNER_RATIO, motion.state4_inner_ratio),
            (kernel.M_STATE4_DEFAULT_SPEED, motion.state4_default_speed_rpm),
        )
        self._command_block = np.zeros((n, kernel.COMMAND_FIELDS))
        self._bulk: Bulk | None = None
        self.native = True
        """Run whole decision periods compiled (`kernel.decision`); False: the Python loop
        (the same numbers; tests compare the two)."""
        self._bind()
        self._read()

    def _pack_params(self) -> Array:
        """The scalar inputs of the compiled steps (`kernel.P_*`), SI units."""
        spec, ball, wheel, hs, lim = self.spec, self.ball_spec, self.spec.wheel, self.spec.handler, self._motor_limits
        return _packed(
            kernel.PARAMS,
            (kernel.P_CURRENT_LIMIT, lim.current),
            (kernel.P_VISCOUS, lim.viscous),
            (kernel.P_INV_SPEED_SCALE, lim.inv_speed_scale),
            (kernel.P_ROLLER_DRAG, wheel.roller_drag),
            (kernel.P_INV_ROLLER_SCALE, 1.0 / traction.ROLLER_SPEED_SCALE),
            (kernel.P_WHEEL_RADIUS, wheel.radius),
            (kernel.P_WHEEL_INERTIA, wheel.inertia),
            (kernel.P_SLIP_SPEED, wheel.slip_speed),
            (kernel.P_PHYSICS_DT, self._physics_dt),
            (kernel.P_BALL_ROLL, ball.rolling_resistance * ball.mass * GRAVITY),
            (kernel.P_BALL_DRAG, ball.mass * ball.drag),
            (kernel.P_SEAT_X, self._seat_x),
            (kernel.P_REACH, hs.reach),
            (kernel.P_HALF_MOUTH, hs.mouth_width / 2),
            (kernel.P_IR_RANGE, hs.ir_range),
            (kernel.P_STIFFNESS, hs.stiffness),
            (kernel.P_DAMPING, hs.damping),
            (kernel.P_CAPTURE_FORCE, hs.capture_force),
            (kernel.P_HOLD_FORCE, hs.hold_force),
            (kernel.P_SLIP_SIGMA, self._slip_sigma),
            (kernel.P_CONTROL_DT, self._control_dt),
            (kernel.P_RAMP_STEP, spec.motion.accel_limit_rpm_s / self.rates.control_hz),
            (kernel.P_KP, spec.pid.kp),
            (kernel.P_KI, spec.pid.ki),
            (kernel.P_KD, spec.pid.kd),
            (kernel.P_PWM_MAX, spec.motor.pwm_max),
            (kernel.P_VOLTS_PER_PWM, spec.motor.supply_voltage / spec.motor.pwm_max),
            (kernel.P_PWM_SIGMA, self._pwm_sigma),
            (kernel.P_PER_REV, self.per_rev),
        )

    # -- commands -------------------------------------------------------------------------

    def set_command(self, index: int, command: Command) -> None:
        """Hand robot ``index``'s motion layer a validated command (used from the next period).

        The five-state controller turns it into wheel targets here, once per command (they hold
        until the next one)."""
        self.commands[index] = command
        wheel: WheelTargets = targets(command, self.spec.motion)
        self.closed_loop[index] = wheel.closed_loop
        self.target[index] = wheel.value
        self.handler_on[index] = wheel.handler_on
        self._stopping[index] = command.state == 0
        self._kicks[index] = command.kick
        self._kicking = bool(self._kicks.any())
        self._bench[index] = False

    def set_commands(self, commands: Sequence[Command]) -> None:
        """`set_command` for every robot at once (one validated command each, robot order):
        the five-state controller compiled (`robosoccer.physics.kernel.targets`, the same
        targets as `robosoccer.robot.motion.targets`), written to the motion layers' arrays."""
        self.commands = list(commands)
        rows = [(c.state, c.heading_deg, c.speed_rpm, c.handler, c.kick) for c in self.commands]
        self._command_block[:] = rows
        kernel.targets(
            self._command_block, self._motion, self.closed_loop, self.target, self.handler_on, self._stopping,
            self._kicks, self._bench,
        )
        self._kicking = any(row[4] > 0 for row in rows)

    def set_wheel_setpoints(self, index: int, rpm: tuple[float, float, float]) -> None:
        """Bench test: bypass robot ``index``'s motion controller and step its wheel PIDs'
        set points straight to ``rpm`` (A, B, C), with no ramp. A later `set_command` ends it."""
        self._bench[index] = True
        self.closed_loop[index] = True
        self.target[index] = rpm
        self._stopping[index] = False

    def place_robot(self, index: int, x: float, y: float, angle: float) -> None:
        """Put robot ``index`` at rest at a pose (world m, rad), its motion layer at rest in state 0."""
        self.world.place_robot(index, x, y, angle)
        self.omega[index] = 0.0
        self.setpoint[index] = 0.0
        self.target[index] = 0.0
        self.pwm[index] = 0.0
        self._volts[index] = 0.0
        self.pid.pwm[index] = 0.0
        self.pid.error[index] = 0.0
        self.pid.integral[index] = 0.0
        self.set_command(index, STOP)
        self._read()

    def place_ball(self, index: int, x: float, y: float) -> None:
        """Put ball ``index`` at rest at (x, y), world m."""
        self.world.place_ball(index, x, y)
        self._read()

    def state_vector(self) -> Array:
        """Everything that evolves, flattened (for exact replay checks): robot poses and
        velocities, wheel speeds and angles, PID state, set points, balls."""
        return np.concatenate(
            [
                self.pose.ravel(), self.velocity.ravel(), self.omega.ravel(), self.wheel_angle.ravel(),
                self.pid.pwm.ravel(), self.setpoint.ravel(), self.ball_position.ravel(), self.ball_velocity.ravel(),
            ]
        )

    # -- stepping -------------------------------------------------------------------------

    def step_control(self) -> None:
        """One control period: motion controller, PID and kicker, then the physics substeps."""
        if self._noise.shape[1]:
            self.rng.standard_normal(out=self._noise[0])
        self._period(0)

    def step_decision(self) -> None:
        """One decision period (`RatesSpec.controls_per_decision` control periods); the same
        random stream as that many `step_control` calls, drawn at once.

        Unless a commanded kick could fire in it (`_may_kick`), the whole period runs in one
        compiled call (`robosoccer.physics.kernel.decision`); otherwise period by period from
        Python, as kicks fire between control periods. Both give the same numbers bit for bit."""
        if self._noise.shape[1]:
            self.rng.standard_normal(out=self._noise)
        if self.world.bulk() is not self._bulk:
            self._bind()
        if self.native and not self._may_kick():
            kernel.decision(*self._decision_args)
            self.steps += self.rates.controls_per_decision * self._substeps
            return
        for period in range(self.rates.controls_per_decision):
            self._period(period)

    def _may_kick(self) -> bool:
        """Whether a commanded kick could fire in the coming decision period: its kicker
        recharges in time and its seat is within reach of the ball plus what the two could close
        in one period at `KICK_CLOSING_SPEED` (exact for the recharge, a bound for the gap)."""
        if not self._kicking:
            return False
        period = self.rates.controls_per_decision * self._control_dt
        gap = self.spec.kicker.reach + KICK_CLOSING_SPEED * period
        for i in np.flatnonzero(self._kicks > 0):
            if self.kicker.recharge[i] > period + 1e-12:
                continue
            seat = handler.seat_world(self.pose[i], self.spec, self.ball_spec)
            if float(np.hypot(*(self.ball_position[self.ball_of[i]] - seat))) <= gap:
                return True
        return False

    def _period(self, period: int) -> None:
        """Control period ``period`` of the decision (its row of the drawn noise)."""
        self._control(period)
        for substep in range(self._substeps):
            self._physics(period, self._slip_row + substep)

    def _control(self, period: int) -> None:
        """One control period, compiled (`robosoccer.physics.kernel.control_period`): encoders
        read the wheels; set points move toward their targets along a straight line in
        wheel-speed space, no wheel faster than `MotionSpec.accel_limit_rpm_s` (a speed-up keeps
        the wheels in proportion and does not outrun what traction gives the chassis; state 0
        stops at once); the incremental PID sets each closed-loop wheel's PWM, open-loop wheels
        (state 2) take theirs as given; and state 0 "deactivates" a motor once it reads 0 rpm
        (paper §II.A.1): its accumulated PID output is dropped and the bridge brakes, instead of
        holding the PWM that balanced the floor while the chassis slid. Then the PWM noise, the
        bridge voltages and the kickers' timers; kicks fire here, at control rate."""
        kernel.control_period(*self._control_args, period, self._pwm_row)
        if self._kicking:
            self._read()
            for i in np.flatnonzero(self._kicks > 0):
                self._kick(int(i), float(self._kicks[i]))

    def _kick(self, i: int, power: float) -> None:
        b = self.ball_of[i]
        seat = handler.seat_world(self.pose[i], self.spec, self.ball_spec)
        offset = self.ball_position[b] - seat
        if not self.kicker.ready(i) or float(np.hypot(*offset)) > self.spec.kicker.reach:
            return
        self.kicker.fire(i)
        heading = self.pose[i, 2]
        speed = power * self.spec.kicker.max_ball_speed
        vel = handler.point_velocity(self.velocity[i], self.pose[i], self.com[i], seat)
        self.world.set_ball_velocity(
            int(b), float(vel[0] + speed * np.cos(heading)), float(vel[1] + speed * np.sin(heading))
        )

    def _read(self) -> None:
        self.world.read(self.pose, self.velocity, self.ball_position, self.ball_velocity)

    def _physics(self, period: int, noise_row: int) -> None:
        """One physics step: bulk read, the compiled wheel/handler/ball arithmetic
        (`robosoccer.physics.kernel.physics_step`) writing one net force and torque per body
        straight into pymunk's bulk array, bulk write, step. ``noise_row``: the row of the
        drawn noise (of control period ``period``) that jitters the wheels' grip."""
        if self.world.bulk() is not self._bulk:
            self._bind()
        self._fetch()
        kernel.physics_step(*self._physics_args, period, noise_row)
        self._push()
        self._space_step(self._physics_dt)
        self.steps += 1

    def _bind(self) -> None:
        """Gather the compiled steps' arguments once (they are the same arrays every step;
        again if the world's bulk arrays are rebuilt)."""
        world = self.world
        bulk = self._bulk = world.bulk()
        self._fetch = bulk.reader.run
        self._push = bulk.writer.run
        self._space_step = world.step
        self._physics_args = (
            bulk.state, np.concatenate([bulk.robot_rows, bulk.ball_rows]), bulk.read_fields, bulk.write_fields,
            bulk.records, self.pose, self.velocity, self.ball_position, self.ball_velocity, self._wheel_const,
            self._wheel_state, self._noise, self._params, self.com, self.ball_of, self.handler_on, self.kicker.pause,
            self._handler_active, self.ir, self._robot_force, self._robot_torque, self._ball_force,
        )
        self._decision_args = (
            world.native(), self.rates.controls_per_decision, self._substeps, self._pwm_row, self._slip_row,
            self._physics_dt, *self._physics_args, self.counts, self.measured_rpm, self.closed_loop, self.target,
            self.setpoint, self._stopping, self._bench, self.pid.pwm, self.pid.error, self.pid.integral, self.pwm,
            self.kicker.recharge,
        )
        self._control_args = (
            self._wheel_state, self.counts, self.measured_rpm, self.closed_loop, self.target, self.setpoint,
            self._stopping, self._bench, self.pid.pwm, self.pid.error, self.pid.integral, self._noise,
            self._params, self.pwm, self.kicker.recharge, self.kicker.pause,
        )

    @property
    def time(self) -> float:
        """Simulated time since the start, s."""
        return self.steps * self._physics_dt

    # -- views ----------------------------------------------------------------------------

    def wheel_rpm(self) -> Array:
        """True wheel speeds, rpm, (n, 3)."""
        return self.omega * RAD_S_TO_RPM
