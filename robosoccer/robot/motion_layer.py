"""`MotionLayers`: the motion layers (the robot's Arduinos) of all robots, as one bank.

What each robot's firmware does, for every robot at once, with one compiled implementation of
each formula:

    command ──► five-state controller ──► targets          once per new command
                (`robosoccer.robot.controller`, paper eqs. 1–8)
    control period (`robosoccer.robot.control`, at `RatesSpec.control_hz`):
        encoders → set-point ramp → incremental PID (+ state 0's deactivation) → driver PWM
        jitter and bridge voltage → kicker timers
    physics step: handler force and IR sensing (`robosoccer.robot.handler.pull`)
    between control periods: kicks (`robosoccer.robot.kicker.KickerBank.kick`; the simulation,
    which owns the ball, applies the ball velocity it returns)

Commands enter through `command` (all robots) and `command_one`, already validated. The bank's
command latch and watchdog (``latch``, a `robosoccer.robot.latch.CommandLatch`) sit in front of
them: each decision its ``select`` turns what arrived for each robot (a fresh command, nothing, a fault) into the
command the layer runs (the fresh one, the last valid one, or state 0 once no valid command
came for `MotionSpec.watchdog`), and that list is what `command` takes.

State lives in two structured arrays so that the compiled code takes few named arguments
(see `robosoccer.physics.params` for the measurement): `wheels` (n, 3) records of
`WHEEL_LAYER` and `robots` (n,) records of `ROBOT_LAYER`. The named attributes (``setpoint``,
``pid_pwm`` …) are numpy views of their fields, for readers and tests.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from robosoccer.command import STOP, Command
from robosoccer.robot import control, controller
from robosoccer.robot.kicker import KickerBank
from robosoccer.robot.latch import CommandLatch
from robosoccer.robot.spec import RobotSpec

Array = NDArray[np.float64]

WHEEL_LAYER = np.dtype(
    [
        ("target", np.float64),  # the controller's target: set point rpm, or PWM counts open loop
        ("setpoint", np.float64),  # the ramped set point, rpm
        ("pid_pwm", np.float64),  # the PID's accumulated output, PWM counts
        ("pid_error", np.float64),  # its last error, rpm
        ("pid_integral", np.float64),  # its accumulated error, rpm·s
        ("ramp_move", np.float64),  # the ramp's move of the set point last period, rpm (0: stepped)
        ("counts", np.float64),  # encoder counts seen so far
        ("measured_rpm", np.float64),  # the encoder's speed of the last period, rpm
        ("pwm", np.float64),  # the PWM the driver applies, counts (jitter included)
        ("closed_loop", np.bool_),  # target is a set point for the PID (False: state 2's PWM)
    ]
)
"""One wheel of one motion layer."""

ROBOT_LAYER = np.dtype(
    [
        ("kick", np.float64),  # commanded kick power, 0..1
        ("recharge", np.float64),  # s until the kicker is charged
        ("pause", np.float64),  # s until the handler pulls again after a kick
        ("handler_on", np.bool_),  # the handler wheels run
        ("stopping", np.bool_),  # state 0
        ("bench", np.bool_),  # bench test: set points stepped, no controller, no ramp
        ("ir", np.bool_),  # the IR sensors see the ball
    ]
)
"""One robot's motion layer, apart from its wheels."""


class MotionLayers:
    """The motion layers of ``n`` robots of one `RobotSpec`, at rest in state 0.

    ``params``: the model record (`robosoccer.physics.params.build`), which also carries the
    firmware's and the controller's constants.
    """

    def __init__(self, n: int, spec: RobotSpec, params: NDArray[np.void]) -> None:
        self.n = n
        self.spec = spec
        self.params = params
        self.wheels = np.zeros((n, 3), WHEEL_LAYER)
        self.robots = np.zeros(n, ROBOT_LAYER)
        w, r = self.wheels, self.robots
        w["closed_loop"] = True
        r["stopping"] = True
        self.commands: list[Command] = [STOP] * n
        """The command each layer runs, robot order."""
        self.kicking = False
        """Whether some robot's command asks for a kick."""
        self._block = np.zeros(n, controller.COMMAND)
        self.target: Array = w["target"]
        self.setpoint: Array = w["setpoint"]
        self.pid_pwm: Array = w["pid_pwm"]
        self.pid_error: Array = w["pid_error"]
        self.pid_integral: Array = w["pid_integral"]
        self.counts: Array = w["counts"]
        self.measured_rpm: Array = w["measured_rpm"]
        self.pwm: Array = w["pwm"]
        self.closed_loop: NDArray[np.bool_] = w["closed_loop"]
        self.kicks: Array = r["kick"]
        self.handler_on: NDArray[np.bool_] = r["handler_on"]
        self.stopping: NDArray[np.bool_] = r["stopping"]
        self.bench: NDArray[np.bool_] = r["bench"]
        self.ir = r["ir"]
        """Whether each robot's IR sensors see the ball (set every physics step), (n,) bool."""
        self.kicker = KickerBank(spec.kicker, r["recharge"], r["pause"])
        self.latch = CommandLatch(n, spec.motion.watchdog)
        """Each layer's command latch and watchdog (`MotionSpec.watchdog`): what the match hands
        `command` each decision is its ``select`` of what arrived."""

    def command(self, commands: Sequence[Command]) -> None:
        """Every layer takes its new command (one validated command each, robot order): the
        compiled five-state controller sets their targets, which hold until the next one."""
        self.commands = list(commands)
        rows = [(c.state, c.heading_deg, c.speed_rpm, c.handler, c.kick) for c in self.commands]
        self._block[:] = rows
        controller.targets(self._block, self.params, self.wheels, self.robots)
        self.kicking = any(row[4] > 0 for row in rows)

    def command_one(self, index: int, command: Command) -> None:
        """Layer ``index`` takes a new command; the others keep theirs."""
        self.commands[index] = command
        block = self._block[index : index + 1]
        block[0] = (command.state, command.heading_deg, command.speed_rpm, command.handler, command.kick)
        controller.targets(block, self.params, self.wheels[index : index + 1], self.robots[index : index + 1])
        self.kicking = bool(self.kicks.any())

    def bench_setpoints(self, index: int, rpm: tuple[float, float, float]) -> None:
        """Bench test: bypass layer ``index``'s controller and step its PIDs' set points straight
        to ``rpm`` (A, B, C), with no ramp. Its next command ends it."""
        self.bench[index] = True
        self.closed_loop[index] = True
        self.target[index] = rpm
        self.stopping[index] = False

    def rest(self, index: int) -> None:
        """Layer ``index`` at rest: set points, targets, PWM and PID state 0, then state 0 commanded."""
        self.setpoint[index] = 0.0
        self.target[index] = 0.0
        self.pwm[index] = 0.0
        self.pid_pwm[index] = 0.0
        self.pid_error[index] = 0.0
        self.pid_integral[index] = 0.0
        self.wheels["ramp_move"][index] = 0.0
        self.command_one(index, STOP)

    def control(self, wheel: NDArray[np.void], noise: Array, period: int) -> None:
        """One control period of every layer (`robosoccer.robot.control.control_period`):
        reads the physics wheels' angles, writes their bridge voltages; ``noise[period]`` holds
        the period's drawn standard normals."""
        control.control_period(self.wheels, self.robots, wheel, noise, self.params, period)
