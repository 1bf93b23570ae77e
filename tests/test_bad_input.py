"""Bad input gets one clear line: random match files and robot TOMLs, load → short match.

The property (issue 13, point 4): whatever a match file or robot TOML holds — keys taken from
the real specs with NaN, ±inf, huge, negative, zero, wrong-typed or nested values, unknown
keys — loading it either raises `ConfigError` with a one-line message naming the file, or
gives a config whose 0.2 s local match runs to its end with a finite state every decision.
Never another exception, never NaN handed to the physics, never an abort. Runs in process.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import typing
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from robosoccer.cli import load_robot
from robosoccer.config import ConfigError, load_toml
from robosoccer.match import Match
from robosoccer.match_config import MatchConfig, load_match
from robosoccer.play import run_match
from robosoccer.record import read_record
from robosoccer.robot.spec import RobotSpec
from robosoccer.transport.config import LinkConfig
from strategies import StrategyError


def _leaves(spec_type: type, prefix: tuple[str, ...] = ()) -> list[tuple[tuple[str, ...], Any]]:
    """Every (key path, declared type) of the frozen spec ``spec_type``, nested specs walked."""
    hints = typing.get_type_hints(spec_type)
    out: list[tuple[tuple[str, ...], Any]] = []
    for item in dataclasses.fields(spec_type):
        hint = hints[item.name]
        if dataclasses.is_dataclass(hint):
            out.extend(_leaves(typing.cast(type, hint), (*prefix, item.name)))
        else:
            out.append(((*prefix, item.name), hint))
    return out


MATCH_KEYS = _leaves(MatchConfig)
ROBOT_KEYS = _leaves(RobotSpec)

_NASTY = st.sampled_from(
    [math.nan, math.inf, -math.inf, 1e300, -1e300, 0.0, -0.0, -1.0, 2**70, -(2**70), 10**400, 5e-324]
)
_WRONG = st.one_of(
    st.booleans(),
    st.text(max_size=12),
    st.lists(st.floats(allow_nan=True), max_size=4),
    st.dictionaries(st.sampled_from(["a", "radius", "x"]), st.integers(-3, 3), max_size=2),
)


@st.composite
def _value(draw: st.DrawFn, hint: Any, default: Any) -> Any:
    """A value for a field of type ``hint`` (default ``default``): sane, scaled, nasty or wrong."""
    kind = draw(st.sampled_from(["scaled", "scaled", "nasty", "wrong", "default"]))
    if kind == "default":
        return default
    if kind == "wrong":
        return draw(_WRONG)
    if isinstance(default, tuple):
        return [draw(_value(type(v), v)) for v in default] if draw(st.booleans()) else draw(_NASTY)
    if isinstance(default, bool) or not isinstance(default, int | float):
        return draw(st.one_of(st.text(max_size=12), _NASTY)) if kind == "nasty" else default
    if kind == "nasty":
        return draw(_NASTY)
    factor = draw(st.sampled_from([-1.0, 0.0, 0.01, 0.5, 0.9, 1.1, 2.0, 10.0, 1000.0]))
    scaled = default * factor if default else factor
    return round(scaled) if isinstance(default, int) else float(scaled)


def _default(spec: Any, path: tuple[str, ...]) -> Any:
    for key in path:
        spec = getattr(spec, key)
    return spec


@st.composite
def _table(draw: st.DrawFn, keys: list[tuple[tuple[str, ...], Any]], base: Any) -> dict[str, Any]:
    """A nested table setting 1–4 random keys of ``keys``, sometimes with an unknown key."""
    table: dict[str, Any] = {}
    for path, hint in draw(st.lists(st.sampled_from(keys), min_size=1, max_size=4)):
        node = table
        for key in path[:-1]:
            node = node.setdefault(key, {})
            if not isinstance(node, dict):
                break
        else:
            node[path[-1]] = draw(_value(hint, _default(base, path)))
    if draw(st.integers(0, 9)) == 0:
        table["nonsense_key"] = 1
    return table


def _toml_value(value: Any) -> str:  # noqa: PLR0911 (one return per TOML type)
    """A TOML literal of a TOML-able Python value (inline tables for dicts)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return "{" + ", ".join(f"{json.dumps(k)} = {_toml_value(v)}" for k, v in value.items()) + "}"


def _toml(table: dict[str, Any]) -> str:
    return "".join(f"{json.dumps(k)} = {_toml_value(v)}\n" for k, v in table.items())


def _clear(error: ConfigError, path: Path) -> None:
    message = str(error)
    assert "\n" not in message and len(message) < 400, message
    assert str(path) in message or "command line" in message, message


def _short_match(config: MatchConfig, record: Path) -> None:
    """0.2 s of the match in process (or to full time, if sooner); every decision's state is finite."""
    played: list[Match] = []

    def finite(match: Match) -> None:
        state = match.sim.state_vector()
        assert all(math.isfinite(float(v)) for v in state), f"non-finite state at t = {match.time}"
        played[:] = [match]

    result = run_match(config, 0, duration=0.2, record=record, progress=finite, link=LinkConfig(transport="local"))
    assert played, "no decision was simulated"
    assert read_record(record).status == "complete"
    assert played[0].done or result.sim_seconds == pytest.approx(0.2, abs=1 / config.rates.decision_hz + 1e-9)


def _load_and_play(text: str, tmp: Path) -> None:
    path = tmp / "random.toml"
    path.write_text(text)
    try:
        config = load_match(str(path))
    except ConfigError as error:
        _clear(error, path)
        event("match file rejected")
        return
    event("match played")
    try:
        _short_match(config, tmp / "random.rsrec")
    except StrategyError as error:  # a random cyan/magenta: one line too (root.main prints it)
        assert "\n" not in str(error)


_SETTINGS = settings(max_examples=int(os.environ.get("BAD_INPUT_EXAMPLES", "60")), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@_SETTINGS
@given(table=_table(MATCH_KEYS, MatchConfig()))
def test_random_match_files_give_a_clear_error_or_a_complete_match(table: dict[str, Any], tmp_path: Path) -> None:
    table.setdefault("players", 1)  # short matches stay short; `players` is drawn too
    _load_and_play(_toml(table), tmp_path)


@_SETTINGS
@given(table=_table(ROBOT_KEYS, RobotSpec()))
def test_random_robot_tomls_give_a_clear_error_or_a_robot_that_plays(table: dict[str, Any], tmp_path: Path) -> None:
    path = tmp_path / "robot.toml"
    path.write_text(_toml(table))
    try:
        load_robot(path)
    except ConfigError as error:
        _clear(error, path)
        return
    _load_and_play(_toml({"players": 1, "robot": table}), tmp_path)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("mass = inf\n", ("mass", "[1, 200] kg", "inf")),
        ("[pid]\nki = nan\n", ("pid", "ki", "nan")),
        ("[wheel]\nangles_deg = [nan, -60.0, 180.0]\n", ("wheel", "angles_deg", "[-360, 360] deg")),
        ("[wheel]\nangles_deg = [60.0, 60.0, 180.0]\n", ("angles_deg", "spread")),
        ("[wheel]\nradius = 0.0\n", ("radius", "[0.01, 0.5] m")),
        ("[motion]\nwatchdog = 1e9\n", ("watchdog", "86400] s")),
        ("mass = 1" + "0" * 400 + "\n", ("mass", "too large")),
        ("[battery]\ncapacity = 0.0\n", ("battery", "capacity", "(0, 1000] Ah")),
        ("[battery]\ninternal_resistance = nan\n", ("battery", "internal_resistance", "[0, 10] Ω")),
        ("[battery]\ncell_ocv = [4.2, 4.1]\n", ("battery", "cell_ocv", "11 values")),
        ("[battery]\ncell_ocv = [3.3, 3.7, 3.7, 3.8, 3.8, 3.8, 3.9, 3.9, 4.0, 4.1, 4.2]\n", ("cell_ocv", "increase")),
        ("[battery]\ninitial_level = 101.0\n", ("battery", "initial_level", "[0, 100] %")),
        ("[spread]\nmounting_tolerance_deg = 45.0\n", ("spread", "mounting_tolerance_deg", "[0, 10] deg")),
        ("[motor]\nsupply_voltage = 18.0\n", ("motor.supply_voltage", "unknown key", "rated_voltage")),
    ],
)
def test_robot_toml_values_are_rejected_with_key_file_and_range(text: str, words: tuple[str, ...], tmp_path: Path) -> None:
    path = tmp_path / "robot.toml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_robot(path)
    _clear(info.value, path)
    for word in words:
        assert word in str(info.value)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("[ball]\nfriction = inf\n", ("ball", "friction", "[0, 2]")),
        ("[robot]\nmass = inf\n", ("robot", "mass", "[1, 200] kg")),
        ("[rates]\nphysics_hz = 1000000000\n", ("rates", "physics_hz", "[1, 100000] Hz")),
        ("[rules]\nhalf_duration = 1e12\n", ("rules", "half_duration", "(0, 86400] s")),
        ("[rules]\nopponent_distance = inf\n", ("rules", "opponent_distance", "finite")),
        ("state_every = 0.0\n", ("state_every", "(0, 86400] s")),
        ('name = "a*b"\n', ("name", "letters")),
    ],
)
def test_match_file_values_are_rejected_with_key_file_and_range(text: str, words: tuple[str, ...], tmp_path: Path) -> None:
    path = tmp_path / "m.toml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_match(str(path))
    _clear(info.value, path)
    for word in words:
        assert word in str(info.value)


@pytest.mark.parametrize(
    ("content", "words"),
    [
        (bytes(range(256)), ("not UTF-8",)),
        (b"a = " + b"[" * 5000 + b"]" * 5000, ("nested too deeply",)),
        (b"a = " + b"{b = " * 3000 + b"1" + b"}" * 3000, ("nested too deeply",)),
        (b"# padding\n" * 200_000, ("larger than",)),
        (b"players = 1\n\x00", ("not valid TOML",)),
    ],
)
def test_unreadable_files_are_one_config_error(content: bytes, words: tuple[str, ...], tmp_path: Path) -> None:
    path = tmp_path / "m.toml"
    path.write_bytes(content)
    with pytest.raises(ConfigError) as info:
        load_toml(path)
    _clear(info.value, path)
    for word in words:
        assert word in str(info.value)


def test_a_directory_or_a_missing_file_is_one_config_error(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="is a directory"):
        load_match(str(tmp_path))
    with pytest.raises(ConfigError, match="no match file"):
        load_match(str(tmp_path / "none.toml"))
    with pytest.raises(ConfigError, match="no match file"):
        load_match("x\x00y")
    with pytest.raises(ConfigError, match="no match file"):
        load_match("y" * 5000)


def test_every_default_lies_in_its_range() -> None:
    """The defaults, every preset pitch and every bundled match construct (ranges include them)."""
    MatchConfig()
    for name in ("1v1", "3v3", "5v5", "11v11", "krsbi"):
        load_match(name)


_NUMERIC = [
    (path, hint) for path, hint in MATCH_KEYS
    if hint in (float, int)
    or (typing.get_origin(hint) is tuple and all(a in (float, int, Ellipsis) for a in typing.get_args(hint)))
]
"""Numbers and tuples of numbers (not the tuples of names or of tables, e.g. ``scenario.end_on``)."""


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, 1e300, -1e300])
@pytest.mark.parametrize(("path", "hint"), _NUMERIC, ids=[".".join(p) for p, _ in _NUMERIC])
def test_every_numeric_field_rejects_non_finite_and_absurd_values(
    path: tuple[str, ...], hint: Any, value: float, tmp_path: Path
) -> None:
    default = _default(MatchConfig(), path)
    leaf: Any = [value] * len(default) if isinstance(default, tuple) else value
    if hint is int:
        leaf = 10**30 if value > 0 else -(10**30)
    table: dict[str, Any] = {path[-1]: leaf}
    for key in reversed(path[:-1]):
        table = {key: table}
    file = tmp_path / "m.toml"
    file.write_text(_toml(table))
    with pytest.raises(ConfigError) as info:
        load_match(str(file))
    _clear(info.value, file)
    assert path[-1] in str(info.value)
