"""A record from before the battery model (issue 18) is refused with one clear line, exit 2."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
from cli_helpers import PLAY_QUICK, robosoccer

from robosoccer.record import read_record
from robosoccer.record.writer import RecordWriter
from robosoccer.resimulation import RecordTooOldError, config_from_header
from robosoccer.verification import verify


def _old_header(header: dict) -> dict:
    """``header`` as the version before the battery model wrote it: the motor rated by its
    supply voltage, motor_sigma in the noise, no battery, no spread."""
    old = copy.deepcopy(header)
    robot = old["config"]["robot"]
    robot["motor"]["supply_voltage"] = robot["motor"].pop("rated_voltage")
    robot["noise"]["motor_sigma"] = 0.03
    robot.pop("battery")
    robot.pop("spread")
    old.pop("spread")
    return old


@pytest.fixture(scope="module")
def old_record(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("old")
    new = folder / "new.rsrec"
    result = robosoccer(*PLAY_QUICK, "--duration", "0.2", "--record", str(new), cwd=folder)
    assert result.returncode == 0, result.stderr
    record = read_record(new)
    header = _old_header(dict(record.header))
    path = folder / "old.rsrec"
    with RecordWriter(path) as writer:
        fields = {k: v for k, v in header.items() if k not in ("k", "version", "seed", "config", "created_by")}
        writer.header(header["seed"], header["config"], created_by=header["created_by"], **fields)
        for entry in record.entries:
            kind = entry["k"]
            writer.entry(kind, **{k: v for k, v in entry.items() if k != "k"})
        writer.finish({k: v for k, v in record.end.items() if k != "k"})
    return path


@pytest.mark.parametrize("flags", [("--verify",), ("--stats",), ("--png", "x.png", "--at", "0")])
def test_replay_of_a_record_before_the_battery_model_is_one_line_exit_2(old_record: Path, flags: tuple) -> None:
    result = robosoccer("replay", str(old_record), *flags, cwd=old_record.parent)
    assert result.returncode == 2, (result.stdout, result.stderr)
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    assert "robot.motor.supply_voltage" in lines[0] and "battery model" in lines[0]
    assert "predates" in lines[0] and str(old_record) in lines[0]
    assert not (old_record.parent / "x.png").exists()


def test_the_library_says_the_same(old_record: Path) -> None:
    header = read_record(old_record).header
    with pytest.raises(RecordTooOldError, match=r"robot\.motor\.supply_voltage.*battery model"):
        config_from_header(header)
    outcome = verify(old_record)
    assert not outcome.ok and "supply_voltage" in outcome.message


def test_only_motor_sigma_left_is_named_too(old_record: Path) -> None:
    header = copy.deepcopy(read_record(old_record).header)
    header["config"]["robot"]["motor"]["rated_voltage"] = header["config"]["robot"]["motor"].pop("supply_voltage")
    with pytest.raises(RecordTooOldError, match=r"robot\.noise\.motor_sigma.*spread"):
        config_from_header(header)
