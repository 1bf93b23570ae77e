"""Spec validation and TOML overrides: bad values raise, errors name the key and the file."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import pytest

from robosoccer.cli import load_robot
from robosoccer.config import ConfigError, load_toml, override
from robosoccer.robot.spec import (
    EncoderSpec,
    HandlerSpec,
    KickerSpec,
    MotionSpec,
    MotorSpec,
    NoiseSpec,
    PidSpec,
    RobotSpec,
    WheelSpec,
)


@pytest.mark.parametrize(
    "build",
    [
        lambda: RobotSpec(mass=-1.0),
        lambda: RobotSpec(mass=0.0),
        lambda: RobotSpec(inertia=0.0),
        lambda: RobotSpec(wheel=WheelSpec(radius=0.0)),
        lambda: RobotSpec(wheel=WheelSpec(radius=-0.05)),
        lambda: RobotSpec(com_offset=(0.1, 0.0)),
        lambda: RobotSpec(com_offset=(0.07, -0.07)),
        lambda: RobotSpec(front_x=0.3),  # beyond the radius
        lambda: RobotSpec(front_x=0.05),  # inside half the mouth width
        lambda: RobotSpec(wheel=WheelSpec(placement_radius=0.25)),  # wheels outside the footprint
        lambda: MotionSpec(state2_pwm_min=40.0, state2_pwm_max=30.0),
        lambda: MotionSpec(state2_heading_min_deg=0.0),
        lambda: MotionSpec(state3_heading_min_deg=90.0, state3_heading_max_deg=90.0),
        lambda: MotionSpec(state4_inner_ratio=1.0),
        lambda: MotionSpec(accel_limit_rpm_s=0.0),
        lambda: MotorSpec(rated_voltage=0.0),
        lambda: MotorSpec(current_limit=-1.0),
        lambda: MotorSpec(gear_ratio=0.5),
        lambda: WheelSpec(angles_deg=(0.0, 120.0)),  # type: ignore[arg-type]
        lambda: WheelSpec(friction_coefficient=0.0),
        lambda: EncoderSpec(ppr=0),
        lambda: EncoderSpec(quadrature=3),
        lambda: PidSpec(kp=-0.05),
        lambda: HandlerSpec(stiffness=0.0),
        lambda: KickerSpec(max_ball_speed=0.0),
        lambda: NoiseSpec(slip_sigma=-0.1),
    ],
)
def test_bad_spec_values_raise_value_error(build: Callable[[], object]) -> None:
    with pytest.raises(ValueError):
        build()


def test_defaults_are_valid_and_replace_revalidates() -> None:
    spec = RobotSpec()
    assert dataclasses.replace(spec, mass=30.0).mass == 30.0
    with pytest.raises(ValueError, match="mass"):
        dataclasses.replace(spec, mass=-3.0)


def test_seat_requires_a_ball_wider_than_the_mouth() -> None:
    with pytest.raises(ValueError):
        RobotSpec().seat_x(0.05)


def test_override_applies_nested_values() -> None:
    spec = override(RobotSpec(), {"mass": 25, "wheel": {"radius": 0.09}, "noise": {"enabled": False}})
    assert spec.mass == 25.0 and isinstance(spec.mass, float)
    assert spec.wheel.radius == 0.09
    assert spec.noise.enabled is False
    assert spec.motor == MotorSpec()


def test_override_unknown_top_level_key_names_key_and_file() -> None:
    with pytest.raises(ConfigError) as info:
        override(RobotSpec(), {"masss": 22.0}, source="robots/heavy.toml")
    message = str(info.value)
    assert "'masss'" in message
    assert "robots/heavy.toml" in message


def test_override_unknown_nested_key_names_dotted_path_and_file() -> None:
    with pytest.raises(ConfigError) as info:
        override(RobotSpec(), {"wheel": {"radiuss": 0.1}}, source="my_robot.toml")
    message = str(info.value)
    assert "wheel.radiuss" in message
    assert "my_robot.toml" in message


def test_override_table_for_a_scalar_and_scalar_for_a_table_are_errors() -> None:
    with pytest.raises(ConfigError, match="wheel"):
        override(RobotSpec(), {"wheel": 0.1}, source="x.toml")
    with pytest.raises(ConfigError, match="mass"):
        override(RobotSpec(), {"mass": {"value": 1}}, source="x.toml")


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "robot.toml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ('mass = "heavy"\n', "mass"),
        ("[wheel]\nradius = true\n", "wheel.radius"),
        ("[encoder]\nppr = 7.5\n", "encoder.ppr"),
        ("[noise]\nenabled = 1\n", "noise.enabled"),
        ("com_offset = [0.01]\n", "com_offset"),
        ('[wheel]\nangles_deg = [60.0, -60.0, "back"]\n', "wheel.angles_deg"),
    ],
)
def test_toml_wrong_type_names_the_key_and_file(tmp_path: Path, text: str, key: str) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(ConfigError) as info:
        load_robot(path)
    message = str(info.value)
    assert f"'{key}'" in message
    assert str(path) in message


def test_toml_value_rejected_by_the_spec_names_the_file(tmp_path: Path) -> None:
    path = _write(tmp_path, "[wheel]\nradius = 0.0\n")
    with pytest.raises(ConfigError) as info:
        load_robot(path)
    assert "wheel" in str(info.value) and "radius" in str(info.value)
    assert str(path) in str(info.value)


def test_toml_overrides_apply(tmp_path: Path) -> None:
    path = _write(tmp_path, "mass = 30\n[motion]\nstate2_pwm_max = 40.0\n")
    spec = load_robot(path)
    assert spec.mass == 30.0
    assert spec.motion.state2_pwm_max == 40.0


def test_invalid_toml_syntax_and_missing_file_are_config_errors(tmp_path: Path) -> None:
    path = _write(tmp_path, "mass = = 3\n")
    with pytest.raises(ConfigError, match=r"robot\.toml"):
        load_toml(path)
    with pytest.raises(ConfigError, match=r"nope\.toml"):
        load_toml(tmp_path / "nope.toml")
