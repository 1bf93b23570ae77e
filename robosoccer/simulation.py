"""`Simulation`: the motion layers of many robots and the floor they drive on.

Composes the two rooms of the model: the robots' motion layers (`robosoccer.robot.motion_layer.
MotionLayers`: five-state controller, encoders, ramp, wheel PIDs, driver, ball handler, kicker)
and the physics (`robosoccer.physics`: the pymunk `World`, motors, traction, rollers, balls).
It builds their constants in one record (`robosoccer.physics.params.build`) and the wheels,
and calls the compiled steps. Time advances in fixed phases:

    control period (control_hz):  encoders → ramp → PID → PWM (+ kicker timers, kicks)
        physics step (physics_hz, `RatesSpec.substeps` per period):
            read bodies → motors → traction (stick/slip) → rollers → ball rolling → handler
            → write net forces → pymunk step

All per-wheel arithmetic is on (n_robots, 3) arrays. Randomness comes only from the generator
handed in, drawn at reset in this order: centres of mass, the manufacturing spread
(`robosoccer.robot.spread`), wheel friction; then the per-period noise. With `NoiseSpec.enabled`
false nothing is drawn and runs repeat exactly. Each robot carries a battery
(`robosoccer.physics.battery`) that the physics step drains.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from robosoccer.ball import BallSpec
from robosoccer.command import Command
from robosoccer.physics import battery as batteries
from robosoccer.physics import params as model_params
from robosoccer.physics import traction, wheels
from robosoccer.physics.decision import decision
from robosoccer.physics.step import physics_step
from robosoccer.physics.world import Bulk, World
from robosoccer.rates import RatesSpec
from robosoccer.robot import encoder, handler
from robosoccer.robot.kinematics import Kinematics
from robosoccer.robot.motion_layer import MotionLayers
from robosoccer.robot.spec import RobotSpec
from robosoccer.robot.spread import Spread, draw
from robosoccer.units import GRAVITY, RAD_S_TO_RPM

Array = NDArray[np.float64]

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
        self.spread: Spread = draw(spec.spread, rng, n) if noisy and spec.spread.enabled else Spread.ideal(n)
        """Each robot's manufacturing spread (`robosoccer.robot.spread`), as drawn at reset."""
        spread = self.spread
        k = m.back_emf_constant * spread.back_emf
        self.resistance = m.resistance * spread.resistance
        mu = np.full(shape, spec.wheel.friction_coefficient)
        if noisy:
            mu *= np.clip(1.0 + rng.normal(0.0, noise.wheel_friction_sigma, size=shape), 0.5, 1.5)
        load = traction.wheel_loads(self.kinematics.positions, com, spec.mass * GRAVITY)
        friction_limit = mu * load
        if on_stand is not None:
            # A robot on a stand: wheels turn in the air, nothing touches the floor.
            friction_limit[np.asarray(on_stand, dtype=bool)] = 0.0
        radius = spec.wheel.radius * spread.radius
        self.rolling_torque = spec.wheel.rolling_resistance * load * radius
        self.com = com
        theta = np.radians(np.asarray(spec.wheel.angles_deg, dtype=float) + spread.mounting_deg)
        rho = spec.wheel.placement_radius
        positions = np.stack([rho * np.cos(theta), rho * np.sin(theta)], axis=-1)
        directions = np.stack([-np.sin(theta), np.cos(theta)], axis=-1)
        per_rev = encoder.counts_per_rev(spec.encoder, m.gear_ratio)
        # The physics wheels (`robosoccer.physics.wheels.WHEEL` records); the named attributes
        # below are views of their fields.
        wheel = self._wheel = wheels.build(
            positions=positions, directions=directions, com=com, back_emf=k * (1.0 - spread.direction / 2),
            back_emf_reverse=k * (1.0 + spread.direction / 2), resistance=self.resistance,
            coulomb=m.friction_torque + self.rolling_torque, friction=friction_limit, load=load, radius=radius,
            angle=spread.encoder_phase * (2.0 * np.pi / per_rev),
        )
        self.k: Array = wheel["back_emf"]
        """Back-EMF (= torque) constants turning forward, V·s/rad, (n, 3)."""
        self.load: Array = wheel["load"]
        """Normal load on each wheel, N, (n, 3)."""
        self.friction_limit: Array = wheel["friction"]
        """Largest traction force each wheel can get from the floor, N, (n, 3)."""
        self.omega: Array = wheel["omega"]
        """Wheel speeds, rad/s, (n, 3)."""
        self.wheel_angle: Array = wheel["angle"]
        """Wheel angles since the start, rad, (n, 3)."""
        self._volts: Array = wheel["volts"]
        self._duty: Array = wheel["duty"]
        self.battery = batteries.build(spec.battery, n)
        """Each robot's battery (`robosoccer.physics.battery.BATTERY` records, (n,))."""
        self.battery_level: Array = self.battery["level"]
        """State of charge, percent, (n,)."""
        self.battery_volts: Array = self.battery["volts"]
        """Terminal voltage of the last physics step, V, (n,)."""
        self.battery_current: Array = self.battery["current"]
        """Current the drivers drew in the last physics step, A, (n,)."""

        self.params = model_params.build(spec, self.ball_spec, self.rates)
        """The compiled model's constants, one record (`robosoccer.physics.params.MODEL`)."""
        p = self.params[0]
        self._substeps = int(p["substeps"])
        self._slip_row = int(p["slip_row"])
        self._physics_dt = float(p["physics_dt"])
        self._control_dt = float(p["control_dt"])
        self._seat_x = float(p["seat_x"])
        # Standard normals, (control period of the decision, row, n, 3), drawn in one call per
        # decision (or per lone control period) in the order the model uses them: each period's
        # PWM noise, then each of its physics substeps' slip jitter (rows only for what is on).
        self._noise = np.zeros((self.rates.controls_per_decision, int(p["noise_rows"]), *shape))

        self.layers = MotionLayers(n, spec, self.params)
        """Every robot's motion layer (`robosoccer.robot.motion_layer.MotionLayers`)."""
        layers = self.layers
        # Views of the motion layers' state, for readers (drills, sensing, tests).
        self.counts = layers.counts
        self.measured_rpm = layers.measured_rpm
        self.pwm = layers.pwm
        self.closed_loop = layers.closed_loop
        self.target = layers.target
        self.setpoint = layers.setpoint
        self.handler_on = layers.handler_on
        self.ir = layers.ir
        self.kicker = layers.kicker
        self.per_rev = per_rev
        """Encoder counts per wheel revolution."""

        self.pose = np.zeros((n, 3))
        self.velocity = np.zeros((n, 3))
        nb = len(balls)
        self.ball_position = np.zeros((nb, 2))
        self.ball_velocity = np.zeros((nb, 2))
        self._bodies = (
            self.pose, self.velocity, self.ball_position, self.ball_velocity, self.com, self.ball_of,
            np.zeros((n, 2)), np.zeros(n), np.zeros((nb, 2)), self.battery,
        )
        self.steps = 0
        self._bulk: Bulk | None = None
        self.native = True
        """Run whole decision periods compiled (`robosoccer.physics.decision.decision`); False:
        the Python loop (the same numbers; tests compare the two)."""
        self._bind()
        self._read()

    # -- commands -------------------------------------------------------------------------

    @property
    def commands(self) -> list[Command]:
        """The command each robot's motion layer runs, robot order."""
        return self.layers.commands

    def set_command(self, index: int, command: Command) -> None:
        """Hand robot ``index``'s motion layer a validated command (used from the next period);
        its five-state controller sets the wheel targets here, once per command."""
        self.layers.command_one(index, command)

    def set_commands(self, commands: Sequence[Command]) -> None:
        """`set_command` for every robot at once (one validated command each, robot order)."""
        self.layers.command(commands)

    def set_wheel_setpoints(self, index: int, rpm: tuple[float, float, float]) -> None:
        """Bench test: bypass robot ``index``'s motion controller and step its wheel PIDs'
        set points straight to ``rpm`` (A, B, C), with no ramp. A later `set_command` ends it."""
        self.layers.bench_setpoints(index, rpm)

    def place_robot(self, index: int, x: float, y: float, angle: float) -> None:
        """Put robot ``index`` at rest at a pose (world m, rad), its motion layer at rest in state 0."""
        self.world.place_robot(index, x, y, angle)
        self.omega[index] = 0.0
        self._volts[index] = 0.0
        self._duty[index] = 0.0
        self.layers.rest(index)
        self._read()

    def place_ball(self, index: int, x: float, y: float) -> None:
        """Put ball ``index`` at rest at (x, y), world m."""
        self.world.place_ball(index, x, y)
        self._read()

    def state_vector(self) -> Array:
        """Everything that evolves, flattened (for exact replay checks): robot poses and
        velocities, wheel speeds and angles, PID state, set points, balls, batteries (charge,
        voltage)."""
        return np.concatenate(
            [
                self.pose.ravel(), self.velocity.ravel(), self.omega.ravel(), self.wheel_angle.ravel(),
                self.layers.pid_pwm.ravel(), self.setpoint.ravel(), self.ball_position.ravel(),
                self.ball_velocity.ravel(), self.battery_level, self.battery_volts,
            ]
        )

    # -- stepping -------------------------------------------------------------------------

    def step_control(self) -> None:
        """One control period: the motion layers (controller, PID, kicker), then the physics substeps."""
        if self._noise.shape[1]:
            self.rng.standard_normal(out=self._noise[0])
        self._period(0)

    def step_decision(self) -> None:
        """One decision period (`RatesSpec.controls_per_decision` control periods); the same
        random stream as that many `step_control` calls, drawn at once.

        Unless a commanded kick could fire in it (`_may_kick`), the whole period runs in one
        compiled call (`robosoccer.physics.decision.decision`); otherwise period by period from
        Python, as kicks fire between control periods. Both give the same numbers bit for bit."""
        if self._noise.shape[1]:
            self.rng.standard_normal(out=self._noise)
        if self.world.bulk() is not self._bulk:
            self._bind()
        if self.native and not self._may_kick():
            decision(*self._decision_args)
            self.steps += self.rates.controls_per_decision * self._substeps
            return
        for period in range(self.rates.controls_per_decision):
            self._period(period)

    def _may_kick(self) -> bool:
        """Whether a commanded kick could fire in the coming decision period: its kicker
        recharges in time and its seat is within reach of the ball plus what the two could close
        in one period at `KICK_CLOSING_SPEED` (exact for the recharge, a bound for the gap)."""
        if not self.layers.kicking:
            return False
        period = self.rates.controls_per_decision * self._control_dt
        gap = self.spec.kicker.reach + KICK_CLOSING_SPEED * period
        for i in np.flatnonzero(self.layers.kicks > 0):
            if self.kicker.recharge[i] > period + 1e-12:
                continue
            seat = handler.seat_world(self.pose[i], self._seat_x)
            if float(np.hypot(*(self.ball_position[self.ball_of[i]] - seat))) <= gap:
                return True
        return False

    def _period(self, period: int) -> None:
        """Control period ``period`` of the decision (its row of the drawn noise)."""
        self._control(period)
        for substep in range(self._substeps):
            self._physics(period, self._slip_row + substep)

    def _control(self, period: int) -> None:
        """One control period of every motion layer (`MotionLayers.control`: encoders, ramp,
        PID and state 0's stop, driver, kicker timers); then the commanded kicks fire, at
        control rate."""
        self.layers.control(self._wheel, self._noise, period)
        if self.layers.kicking:
            self._read()
            for i in np.flatnonzero(self.layers.kicks > 0):
                self._kick(int(i), float(self.layers.kicks[i]))

    def _kick(self, i: int, power: float) -> None:
        """Robot ``i``'s kicker at ``power`` (`robosoccer.robot.kicker.KickerBank.kick`); a
        kick that fires sets its ball's velocity."""
        b = int(self.ball_of[i])
        kicked = self.kicker.kick(
            i, power, pose=self.pose[i], velocity=self.velocity[i], com=self.com[i], ball=self.ball_position[b],
            seat_x=self._seat_x,
        )
        if kicked is not None:
            self.world.set_ball_velocity(b, *kicked)

    def _read(self) -> None:
        self.world.read(self.pose, self.velocity, self.ball_position, self.ball_velocity)

    def _physics(self, period: int, noise_row: int) -> None:
        """One physics step: bulk read, the compiled step (`robosoccer.physics.step.physics_step`)
        writing one net force and torque per body straight into pymunk's bulk array, bulk write,
        step. ``noise_row``: the row of the drawn noise (of control period ``period``) that
        jitters the wheels' grip."""
        if self.world.bulk() is not self._bulk:
            self._bind()
        self._fetch()
        physics_step(*self._physics_args, period, noise_row)
        self._push()
        self._space_step(self._physics_dt)
        self.steps += 1

    def _bind(self) -> None:
        """Gather the compiled calls' arguments once (the same arrays every step; again if the
        world's bulk arrays are rebuilt)."""
        world = self.world
        bulk = self._bulk = world.bulk()
        self._fetch = bulk.reader.run
        self._push = bulk.writer.run
        self._space_step = world.step
        rows = np.concatenate([bulk.robot_rows, bulk.ball_rows])
        arrays = (bulk.state, rows, bulk.read_fields, bulk.write_fields, bulk.records)
        layers = self.layers
        self._physics_args = (arrays, self._bodies, self._wheel, layers.robots, self._noise, self.params)
        self._decision_args = (
            world.native(), arrays, self._bodies, self._wheel, layers.wheels, layers.robots, self._noise, self.params,
        )

    @property
    def time(self) -> float:
        """Simulated time since the start, s."""
        return self.steps * self._physics_dt

    # -- views ----------------------------------------------------------------------------

    def wheel_rpm(self) -> Array:
        """True wheel speeds, rpm, (n, 3)."""
        return self.omega * RAD_S_TO_RPM
