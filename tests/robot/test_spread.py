"""Robots that differ (issue 18): seeded manufacturing spread within stated tolerances, recorded;
and the ramp's feed-forward that keeps the floor free of overshoot."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from robosoccer.calibrate import floor_overshoot_of, left_right_spread, paper_conditions
from robosoccer.match import Match
from robosoccer.match_config import load_match
from robosoccer.play import run_match
from robosoccer.record import read_record
from robosoccer.record.writer import RecordWriter
from robosoccer.robot.spec import NoiseSpec, RobotSpec, SpreadSpec
from robosoccer.robot.spread import Spread, draw
from robosoccer.simulation import RobotPlacement, Simulation
from robosoccer.verification import verify

SPEC = RobotSpec()


def _sim(spec: RobotSpec, n: int = 20, seed: int = 4) -> Simulation:
    return Simulation(spec, [RobotPlacement(3.0 * i, 0.0) for i in range(n)], np.random.default_rng(seed))


def test_every_draw_lies_within_its_tolerance_and_robots_differ() -> None:
    s = SPEC.spread
    spread = _sim(SPEC, 50).spread
    assert np.abs(spread.back_emf - 1).max() <= s.motor_tolerance
    assert np.abs(spread.resistance - 1).max() <= s.motor_tolerance
    assert np.abs(spread.direction).max() <= s.direction_tolerance
    assert np.abs(spread.radius - 1).max() <= s.wheel_radius_tolerance
    assert np.abs(spread.mounting_deg).max() <= s.mounting_tolerance_deg
    assert ((spread.encoder_phase >= 0) & (spread.encoder_phase < 1)).all()
    # every quantity really varies, robot to robot and wheel to wheel (the direction per robot)
    for name in ("back_emf", "resistance", "radius", "mounting_deg", "encoder_phase"):
        values = getattr(spread, name)
        assert np.unique(values).size == values.size, name
    assert (spread.direction == spread.direction[:, :1]).all() and np.unique(spread.direction[:, 0]).size == 50


def test_the_physics_wheels_carry_the_drawn_robot() -> None:
    sim = _sim(SPEC, 3)
    w, sp, m = sim._wheel, sim.spread, SPEC.motor
    k = m.back_emf_constant * sp.back_emf
    np.testing.assert_allclose(w["back_emf"], k * (1 - sp.direction / 2), rtol=1e-15)
    np.testing.assert_allclose(w["back_emf_reverse"], k * (1 + sp.direction / 2), rtol=1e-15)
    np.testing.assert_allclose(1 / w["inv_resistance"], m.resistance * sp.resistance, rtol=1e-14)
    np.testing.assert_allclose(w["radius"], SPEC.wheel.radius * sp.radius, rtol=1e-15)
    theta = np.arctan2(-w["drive_x"], w["drive_y"])  # drive = (−sin θ, cos θ)
    want = np.radians(np.array(SPEC.wheel.angles_deg) + sp.mounting_deg)
    np.testing.assert_allclose(np.angle(np.exp(1j * (theta - want))), 0.0, atol=1e-12)
    np.testing.assert_allclose(w["angle"] * sim.per_rev / (2 * np.pi), sp.encoder_phase, rtol=1e-12)


@pytest.mark.parametrize(
    "spec",
    [dataclasses.replace(SPEC, spread=SpreadSpec(enabled=False)), RobotSpec(noise=NoiseSpec(enabled=False))],
    ids=["spread off", "noise off"],
)
def test_off_every_robot_is_the_drawing(spec: RobotSpec) -> None:
    sim = _sim(spec, 4)
    ideal = Spread.ideal(4)
    for name in ideal.to_record():
        np.testing.assert_array_equal(getattr(sim.spread, name), getattr(ideal, name))
    assert (sim._wheel["back_emf"] == SPEC.motor.back_emf_constant).all()
    assert (sim._wheel["radius"] == SPEC.wheel.radius).all()


def test_the_spread_comes_from_the_seed() -> None:
    a, b, c = _sim(SPEC, 5, seed=1).spread, _sim(SPEC, 5, seed=1).spread, _sim(SPEC, 5, seed=2).spread
    assert a.to_record() == b.to_record() != c.to_record()
    assert draw(SPEC.spread, np.random.default_rng(0), 2).to_record() == draw(
        SPEC.spread, np.random.default_rng(0), 2
    ).to_record()


def test_left_and_right_turns_differ_like_the_papers_robot_only_with_spread() -> None:
    spec = paper_conditions(SPEC)
    (row,) = left_right_spread(spec, 3, robots=8)
    assert row.paper == pytest.approx(0.0263, abs=1e-4)
    assert row.paper / 2 <= row.sim <= row.paper * 2
    (ideal,) = left_right_spread(paper_conditions(SPEC, ideal=True), 3, robots=8)
    assert ideal.sim < 0.01 and ideal.ok


def test_the_ramp_feed_forward_keeps_the_floor_free_of_overshoot() -> None:
    spec = paper_conditions(SPEC)
    with_ff = floor_overshoot_of(spec, seed=1, runs=3)
    plain = floor_overshoot_of(dataclasses.replace(spec, pid=dataclasses.replace(spec.pid, feedforward=0.0)), 1, 3)
    assert with_ff < 0.02
    assert plain > 0.05


def test_a_match_records_its_robots_and_verify_checks_them(tmp_path: Path) -> None:
    path = tmp_path / "m.rsrec"
    run_match(load_match("1v1"), 7, duration=0.2, record=path)
    record = read_record(path)
    assert record.header["spread"] == Match(load_match("1v1"), 7).sim.spread.to_record()
    assert verify(path).ok
    forged = tmp_path / "forged.rsrec"
    header = dict(record.header)
    header["spread"] = {**header["spread"], "radius": [[1.0, 1.0, 1.0]] * 2}
    with RecordWriter(forged) as writer:
        extra = {k: v for k, v in header.items() if k not in ("k", "version", "seed", "config", "created_by")}
        writer.header(header["seed"], header["config"], created_by=header["created_by"], **extra)
        for entry in record.entries:
            writer.entry(entry["k"], **{k: v for k, v in entry.items() if k != "k"})
        writer.finish({k: v for k, v in record.end.items() if k != "k"})
    outcome = verify(forged)
    assert not outcome.ok and "spread" in outcome.message
