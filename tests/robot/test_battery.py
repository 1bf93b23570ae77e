"""The battery (issue 18): the motor keeps its own constants, the pack's voltage sags under current
and falls with the charge, and every robot's level reaches its sense, the world view and the record."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from robosoccer.command import Command
from robosoccer.drills import Drill, Step, run_batch
from robosoccer.match import Match
from robosoccer.match_config import load_match
from robosoccer.robot.spec import BatterySpec, NoiseSpec, RobotSpec
from robosoccer.simulation import RobotPlacement, Simulation
from robosoccer.transport import codec

QUIET = RobotSpec(noise=NoiseSpec(enabled=False))


def _flat(volts: float, **fields: float) -> BatterySpec:
    """A pack that rests at ``volts`` whatever its charge (a bench supply)."""
    return BatterySpec(cell_ocv=tuple(volts / 6 + 1e-6 * i for i in range(11)), **fields)


def _free_running_rpm(volts: float) -> float:
    """Mean true wheel speed of a robot on a stand at full PWM from a stiff ``volts`` supply."""
    spec = dataclasses.replace(QUIET, battery=_flat(volts, internal_resistance=0.0))
    sim = Simulation(spec, [RobotPlacement(0.0, 0.0)], np.random.default_rng(0), on_stand=[True])
    sim.set_wheel_setpoints(0, (2000.0, 2000.0, 2000.0))  # the PID saturates at full PWM
    for _ in range(2 * sim.rates.control_hz):
        sim.step_control()
    assert (np.abs(sim.pwm[0]) == 255.0).all()
    return float(sim.wheel_rpm()[0].mean())


def test_a_weaker_battery_weakens_the_motor_instead_of_redefining_it() -> None:
    full = _free_running_rpm(24.0)
    assert full == pytest.approx(500.0, rel=0.03)  # the datasheet's no-load speed, less friction
    assert _free_running_rpm(18.0) / full == pytest.approx(0.75, abs=0.01)
    assert _free_running_rpm(12.0) / full == pytest.approx(0.50, abs=0.015)
    k, resistance = QUIET.motor.back_emf_constant, QUIET.motor.resistance
    assert (k, resistance) == (pytest.approx(0.4584, abs=1e-4), pytest.approx(1.375, abs=1e-3))


def test_the_voltage_sags_under_current_and_recovers_at_rest() -> None:
    sim = Simulation(QUIET, [RobotPlacement(0.0, 0.0)], np.random.default_rng(0))
    rest = QUIET.battery.open_circuit_voltage(100.0)
    assert sim.battery_volts[0] == pytest.approx(rest) and rest == pytest.approx(25.2)
    sim.set_command(0, Command(1, 0.0, 350.0))
    sags = []
    for _ in range(150):
        sim.step_control()
        sags.append(rest - sim.battery_volts[0])
    # Accelerating 21 kg draws amperes: the drop is I·R_int on top of the charge used.
    assert max(sags) > 0.3
    assert sim.battery_current[0] > 1.0
    ocv = QUIET.battery.open_circuit_voltage(float(sim.battery_level[0]))
    assert sim.battery_volts[0] == pytest.approx(ocv - sim.battery_current[0] * 0.08, abs=1e-9)
    sim.set_command(0, Command(0))
    for _ in range(600):
        sim.step_control()
    level = float(sim.battery_level[0])
    assert sim.battery_current[0] == 0.0  # stopped, deactivated: nothing drawn, no regeneration stored
    assert sim.battery_volts[0] == pytest.approx(QUIET.battery.open_circuit_voltage(level), abs=1e-12)


def test_the_charge_falls_by_the_current_drawn() -> None:
    spec = dataclasses.replace(QUIET, battery=dataclasses.replace(QUIET.battery, capacity=0.05))
    sim = Simulation(spec, [RobotPlacement(0.0, 0.0)], np.random.default_rng(0))
    sim.set_command(0, Command(2, 120.0, 0.0))
    levels = [float(sim.battery_level[0])]
    charge = 0.0  # A·s, summed from the current of every physics step
    dt = 1.0 / sim.rates.physics_hz
    for _ in range(300):
        sim._control(0)
        for _ in range(sim.rates.substeps):
            sim._physics(0, 0)
            charge += float(sim.battery_current[0]) * dt
        levels.append(float(sim.battery_level[0]))
    assert all(b <= a for a, b in itertools.pairwise(levels))
    assert charge > 0.1  # a slow state 2 turn draws a tenth of an ampere or so
    assert levels[-1] == pytest.approx(100.0 - charge / (0.05 * 3600.0) * 100.0, abs=1e-9)


def test_regeneration_is_not_stored() -> None:
    sim = Simulation(QUIET, [RobotPlacement(0.0, 0.0)], np.random.default_rng(0))
    sim.set_command(0, Command(1, 0.0, 350.0))
    for _ in range(450):
        sim.step_control()
    before = float(sim.battery_level[0])
    sim.set_command(0, Command(1, 0.0, 50.0))  # slowing down: the motors brake, the bus gets current back
    levels = []
    for _ in range(150):
        sim.step_control()
        levels.append(float(sim.battery_level[0]))
    assert min(sim.battery_current) >= 0.0
    assert all(level <= before for level in levels)


def test_state2_turns_take_longer_at_low_charge() -> None:
    def turn_time(level: float) -> float:
        spec = dataclasses.replace(QUIET, battery=dataclasses.replace(QUIET.battery, initial_level=level))
        traj = run_batch([Drill((Step(Command(2, 30.0, 0.0), 12.0),))], spec, seed=0)[0]
        done = np.abs(traj.pose[:, 2]) >= 2 * math.pi
        return float(traj.t[np.argmax(done)])

    full, half, low = turn_time(100.0), turn_time(50.0), turn_time(5.0)
    assert full < half < low
    assert low / full > 1.1  # 20.9 V instead of 25.2 V at rest: open-loop PWM turns slower


def test_every_robot_senses_its_battery_and_viewers_see_it() -> None:
    match = Match(load_match("1v1"), 0)
    senses = match.observe()
    assert [s.battery_level for s in senses] == [100.0, 100.0]
    for _ in range(100):
        match.apply([Command(1, 0.0, 350.0), Command(2, 90.0, 0.0)])
    senses = match.observe()
    levels = match.sim.battery_level
    assert [s.battery_level for s in senses] == levels.tolist()
    assert 99.0 < levels[0] <= 100.0 and 99.0 < levels[1] <= 100.0
    view = match.view()
    assert [r.battery_level for r in view.robots] == levels.tolist()
    message = codec.sense_message("m1", "cyan", 100, senses[0])
    back = codec.decode_sense(codec.encode(message))
    assert back.battery_level == senses[0].battery_level and back.sense() == senses[0]
    world = codec.decode_world(codec.encode(codec.world_message("m1", 100, view)))
    assert world.view().robots[0].battery_level == levels[0]
    # The record's state vector ends with every robot's charge and voltage (bit-for-bit replay).
    state = match.sim.state_vector()
    n = len(match.robots)
    assert state[-2 * n : -n].tolist() == levels.tolist()


def test_a_sense_with_an_impossible_battery_level_does_not_decode() -> None:
    match = Match(load_match("1v1"), 0)
    sense = dataclasses.replace(match.observe()[0], battery_level=101.0)
    with pytest.raises(codec.DecodeError, match="battery_level"):
        codec.decode_sense(codec.encode(codec.sense_message("m1", "cyan", 0, sense)))


@pytest.mark.parametrize("bad", [{"capacity": 0.0}, {"internal_resistance": math.nan}, {"initial_level": -1.0}])
def test_bad_battery_values_are_rejected(bad: dict[str, float]) -> None:
    with pytest.raises(ValueError, match=next(iter(bad))):
        BatterySpec(**bad)


def test_level_and_voltage_are_inverse() -> None:
    pack = BatterySpec()
    for level in (0.0, 3.0, 10.0, 55.5, 77.0, 100.0):
        assert pack.level_at(pack.open_circuit_voltage(level)) == pytest.approx(level, abs=1e-9)
    assert pack.level_at(10.0) == 0.0 and pack.level_at(40.0) == 100.0
    assert pack.open_circuit_voltage(pack.level_at(24.0)) == pytest.approx(24.0)
