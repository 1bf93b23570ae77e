"""A match file's [scenario] table: a malformed one names the key and the file."""

from __future__ import annotations

from pathlib import Path

import pytest

from robosoccer.config import ConfigError
from robosoccer.match_config import load_match

GOOD = """
players = 1
pitch = "msl_min"

[scenario]
end_on = ["goal"]
time_limit = 10.0

[scenario.ball]
x = [1.0, 2.0]

[[scenario.robots]]
robot = "cyan_0"
x = -1.0

[[scenario.robots]]
robot = "magenta_0"
x = 3.0
parked = true
"""


def write(tmp_path: Path, text: str) -> str:
    path = tmp_path / "drill.toml"
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_a_good_scenario_loads_and_names_the_bundled_academy_files(tmp_path: Path) -> None:
    config = load_match(write(tmp_path, GOOD))
    assert config.scenario.enabled and config.scenario.robots[1].parked
    assert "scenario" in config.to_dict() and "scenario" not in load_match("1v1").to_dict()
    with pytest.raises(ConfigError, match="academy/empty_goal"):
        load_match("academy/no_such_drill")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("time_limit = 10.0", "time_limt = 10.0"), r"unknown key 'scenario.time_limt' in .*drill.toml"),
        (('end_on = ["goal"]', 'end_on = ["gaol"]'), r"scenario in .*drill.toml: end_on: unknown event kind 'gaol'"),
        (('x = -1.0', 'x = "left"'), r"key 'scenario.robots\[0\].x' in .*drill.toml"),
        (('x = -1.0', 'x = [1.0, -1.0]'), r"scenario.robots\[0\] in .*drill.toml: x must be \[low, high\]"),
        (('robot = "cyan_0"\n', ''), r"key 'scenario.robots\[0\].robot' in .*drill.toml: required"),
        (('robot = "magenta_0"', 'robot = "cyan_0"'), r"scenario in .*drill.toml: robots: cyan_0 is placed twice"),
        (('robot = "magenta_0"', 'robot = "magenta_1"'), r"scenario.robots in .*drill.toml: .*missing: \['magenta_0'\]"),
        (('robot = "magenta_0"', 'robot = "magenta"'), r"scenario.robots\[1\] in .*drill.toml: robot must name a robot"),
        (("parked = true", 'parked = true\n[scenario.reward]\ngoal = "a lot"'),
         r"key 'scenario.reward.goal' in .*drill.toml: expected a number"),
        (('x = [1.0, 2.0]', 'held_by = "cyan_3"'), r"scenario in .*drill.toml: ball.held_by: cyan_3 has no"),
        (('time_limit = 10.0', 'learners = "magenta"'),
         r"scenario.robots in .*drill.toml: learning robots cannot be parked: magenta_0"),
    ],
)
def test_a_malformed_scenario_names_the_key_and_the_file(tmp_path: Path, change: tuple[str, str], message: str) -> None:
    old, new = change
    assert old in GOOD
    with pytest.raises(ConfigError, match=message):
        load_match(write(tmp_path, GOOD.replace(old, new, 1)))
