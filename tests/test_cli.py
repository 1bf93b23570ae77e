"""The command line as a real subprocess: its entry points, its lazy imports, and `robosoccer
calibrate` (the JSON table, and a bad --robot file)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

H = (30, 60, 90, 120, 150, 180)
STABLE_NAMES = {
    "max_speed",
    "stop_time",
    "state1_direction_error",
    "state1_facing_error",
    *(f"state2_rotation_right_{h}" for h in H),
    *(f"state2_rotation_left_{h}" for h in H),
    "state2_pivot_drift",
    "state2_left_right_spread",
    "floor_overshoot",
    "state3_catch_rate",
    "state3_catch_close_wide",
    "state4_ball_shift",
    "dribble_forward",
    "dribble_backward",
    "pid_overshoot",
}


ROOT = Path(__file__).resolve().parents[1]
"""The project root: the CLI runs from there, as `python -m` would be run by a user (and so it
does not depend on how fresh the editable install's package map is)."""


def _robosoccer(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "robosoccer.cli", *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=180,
        check=False,
    )


SUBCOMMANDS = ("calibrate", "bench", "play", "strategy", "router", "watch", "replay", "export", "tournament", "train",
               "evaluate")


@pytest.mark.parametrize("module", ["robosoccer", "robosoccer.cli"])
def test_python_m_lists_every_subcommand(module: str) -> None:
    result = subprocess.run(
        [sys.executable, "-m", module, "--help"], capture_output=True, text=True, cwd=ROOT, timeout=60, check=False
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("usage: robosoccer ")
    assert "{" + ",".join(SUBCOMMANDS) + "}" in result.stdout


def test_console_script_is_cli_main() -> None:
    import tomllib

    from robosoccer import cli

    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts == {"robosoccer": "robosoccer.cli:main"}
    assert callable(cli.main)


def test_usage_error_and_missing_subcommand_exit_2() -> None:
    for args in ((), ("bogus",), ("play",), ("replay", "x.rsrec")):
        result = _robosoccer(*args)
        assert result.returncode == 2, (args, result.stderr)
        assert result.stderr.strip(), args


def test_building_the_parser_imports_no_engine() -> None:
    """`robosoccer --help` stays instant: the subcommands import the engine only when they run."""
    code = (
        "import sys; from robosoccer.cli import build_parser; build_parser(); "
        "print(' '.join(sorted(sys.modules)))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert result.returncode == 0, result.stderr
    loaded = set(result.stdout.split())
    assert "robosoccer.cli.play" in loaded and "robosoccer.cli.replay" in loaded
    heavy = ("pymunk", "zenoh", "numba", "pettingzoo", "gymnasium", "tqdm", "PIL")
    engine = ("robosoccer.match", "robosoccer.simulation", "robosoccer.physics", "robosoccer.env", "robosoccer.render")
    assert sorted(m for m in loaded if m.split(".")[0] in heavy or m.startswith(engine)) == []


@pytest.fixture(scope="module")
def calibrate_json() -> subprocess.CompletedProcess[str]:
    """One run of `robosoccer calibrate --json` shared by the assertions below (~8 s)."""
    return _robosoccer("calibrate", "--json")


@pytest.fixture(scope="module")
def report(calibrate_json: subprocess.CompletedProcess[str]) -> dict[str, Any]:
    lines = [line for line in calibrate_json.stdout.splitlines() if line.strip()]
    assert len(lines) == 1, calibrate_json.stdout
    data = json.loads(lines[0])
    assert isinstance(data, dict)
    return data


def test_calibrate_exits_zero(calibrate_json: subprocess.CompletedProcess[str]) -> None:
    assert calibrate_json.returncode == 0, calibrate_json.stderr


def test_calibrate_prints_one_json_object_with_experiments(report: dict[str, Any]) -> None:
    assert isinstance(report["experiments"], list)
    assert report["experiments"]


def test_every_experiment_has_the_documented_fields(report: dict[str, Any]) -> None:
    for entry in report["experiments"]:
        assert {"name", "paper", "sim", "unit", "ok"} <= set(entry), entry
        assert isinstance(entry["name"], str) and isinstance(entry["unit"], str)
        assert isinstance(entry["paper"], int | float) and isinstance(entry["sim"], int | float)
        assert isinstance(entry["ok"], bool)


def test_all_stable_names_present_once(report: dict[str, Any]) -> None:
    names = [entry["name"] for entry in report["experiments"]]
    assert set(names) >= STABLE_NAMES, sorted(STABLE_NAMES - set(names))
    assert len(names) == len(set(names))


def test_all_experiments_ok(report: dict[str, Any]) -> None:
    failed = [(e["name"], e["paper"], e["sim"]) for e in report["experiments"] if not e["ok"]]
    assert failed == []


def test_unknown_key_in_robot_file_exits_2_naming_key_and_file(tmp_path: Path) -> None:
    robot = tmp_path / "robot.toml"
    robot.write_text("mass = 21.0\n[wheel]\nradiuss = 0.09\n")
    result = _robosoccer("calibrate", "--json", "--robot", str(robot))
    assert result.returncode == 2
    assert "wheel.radiuss" in result.stderr
    assert str(robot) in result.stderr
    assert result.stdout == ""


def test_the_watchdog_flag_sets_the_robot_firmwares_watchdog(tmp_path: Path) -> None:
    from robosoccer.record import read_record

    play = ("play", "1v1", "--transport", "local", "--duration", "0.2", "--quiet", "--record")
    result = _robosoccer(*play, str(tmp_path / "w.rsrec"), "--watchdog", "0.3")
    assert result.returncode == 0, result.stderr
    header = read_record(tmp_path / "w.rsrec").header
    assert header is not None and header["config"]["robot"]["motion"]["watchdog"] == 0.3
    bad = _robosoccer(*play, str(tmp_path / "b.rsrec"), "--watchdog", "-1")
    assert bad.returncode == 2 and "watchdog" in bad.stderr
