"""Rebuilding a match from its record: the config and seed of the header, the commands of a tick.

A record holds the seed, the fully resolved config and the commands actually applied at every
decision. The engine is deterministic for those, so `match_from_header` and `commands_of` are
all a re-simulation needs (no strategy runs); `robosoccer.replay` renders one,
`robosoccer.verification` compares one with everything the record stores.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from robosoccer.command import Command
from robosoccer.config import ConfigError, override
from robosoccer.match import Match
from robosoccer.match_config import MatchConfig

RETIRED_KEYS = {
    ("robot", "motor", "supply_voltage"): "the battery model (issue 18: the motor's constants are its own, "
    "rated at robot.motor.rated_voltage, and robot.battery supplies the voltage)",
    ("robot", "noise", "motor_sigma"): "the manufacturing spread (issue 18: robot.spread.motor_tolerance)",
}
"""Config keys of older records that this version has no meaning for, and what replaced them."""


class RecordTooOldError(ConfigError):
    """A record's header holds a key from before a model change (`RETIRED_KEYS`): this version
    cannot re-simulate it. The message names the key and the change."""


def config_from_header(header: Mapping[str, Any]) -> MatchConfig:
    """Rebuild the `MatchConfig` a record's header stores (`ConfigError` if it is not one;
    `RecordTooOldError` if it predates a model change this version cannot re-simulate)."""
    table = dict(header["config"])
    for path, change in RETIRED_KEYS.items():
        node: Any = table
        for key in path:
            node = node.get(key) if isinstance(node, Mapping) else None
        if node is not None:
            raise RecordTooOldError(
                f"record header: key '{'.'.join(path)}' is from before {change}; this record predates it "
                "and cannot be re-simulated by this version"
            )
    return override(MatchConfig(), table, source="record header")


def match_from_header(header: Mapping[str, Any]) -> Match:
    """A fresh `Match` of the header's config and seed, at decision 0."""
    seed = header["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise ValueError(f"the header's seed {seed!r} is not an integer")
    return Match(config_from_header(header), seed)


def command_from_fields(fields: list[float]) -> Command:
    """Inverse of `robosoccer.match.command_fields` (`CommandError` for an invalid command)."""
    state, heading, speed, handler, kick = fields
    return Command(int(state), float(heading), float(speed), bool(handler), float(kick))


def commands_of(tick: Mapping[str, Any]) -> list[Command]:
    """The commands a tick entry stores, one per robot in `Match.robots` order."""
    return [command_from_fields(list(fields)) for fields in tick["commands"]]
