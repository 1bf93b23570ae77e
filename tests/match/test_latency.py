"""The lockstep's latency: with 0 (the default) a decision's command acts in its own period;
with 1 (the overlapped lockstep) in the next, as on a real robot. The record tells which
command acted when."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from robosoccer.command import Command
from robosoccer.match_config import load_match
from robosoccer.play import run_match
from robosoccer.record import read_record
from robosoccer.sense import MatchInfo, Sense
from robosoccer.transport.config import LinkConfig

DECISION_HZ = 50


class Clocked:
    """State 1 with the heading telling the decision it was decided at (0..89 degrees)."""

    def reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        del info, rng

    def decide(self, sense: Sense) -> Command:
        return Command(1, float(round(sense.t * DECISION_HZ) % 90), 50.0)


def applied_headings(path: Path) -> dict[int, float]:
    """Decision tick → heading of robot 0's applied command, for ticks where it was not held."""
    record = read_record(path)
    out = {}
    for entry in record.entries:
        if entry["k"] == "tick" and entry["commands"][0][0] == 1.0:
            out[entry["tick"]] = entry["commands"][0][1]
    return out


@pytest.mark.parametrize("latency", [0, 1])
def test_a_command_acts_latency_decisions_after_its_sense(tmp_path: Path, latency: int) -> None:
    path = tmp_path / f"l{latency}.rsrec"
    run_match(
        load_match("1v1"), 3, duration=3.0, cyan="tests.match.test_latency:Clocked", record=path,
        link=LinkConfig(latency=latency),
    )
    headings = applied_headings(path)
    assert len(headings) > 20  # past the kick-off stoppage, robot 0 drove on its commands
    # A record's tick k is the period after decision k; its sense was taken at its start.
    for tick, heading in headings.items():
        assert heading == float((tick - 1 - latency) % 90), tick


def test_the_first_period_of_an_overlapped_match_is_state_0(tmp_path: Path) -> None:
    path = tmp_path / "first.rsrec"
    run_match(
        load_match("1v1"), 3, duration=0.1, cyan="tests.match.test_latency:Clocked", record=path,
        link=LinkConfig(latency=1),
    )
    record = read_record(path)
    assert record.header is not None and record.header["latency"] == 1
    first = next(e for e in record.entries if e["k"] == "tick")
    assert all(command[0] == 0.0 for command in first["commands"])


def test_latency_is_zero_or_one() -> None:
    with pytest.raises(ValueError, match="latency"):
        LinkConfig(latency=2)


def test_the_default_is_latency_0_and_the_record_says_so(tmp_path: Path) -> None:
    path = tmp_path / "default.rsrec"
    run_match(load_match("1v1"), 3, duration=0.1, record=path)
    record = read_record(path)
    assert record.header is not None and record.header["latency"] == 0
