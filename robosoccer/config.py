"""Overriding frozen spec dataclasses from TOML tables: unknown keys and bad values raise.

Every spec in robosoccer is a frozen dataclass with defaults in code. A TOML file states only
what differs; `override` walks the table, replaces fields (recursing into nested specs) and lets
each spec's ``__post_init__`` check the values. Errors name the key path and the file.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import types
import typing
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

T = TypeVar("T")

DAY_S = 86_400.0
"""The longest duration any setting may have, s: a match lasts minutes, a day is absurd."""
MAX_FILE_BYTES = 1 << 20
"""Largest config file read, bytes: a match file or robot TOML is a few hundred bytes."""


class ConfigError(ValueError):
    """A config file or table has an unknown key or a bad value; the message names both."""


class FieldValueError(ValueError):
    """A spec's ``__post_init__`` rejects the value of one of its fields, ``key`` (a dotted
    path below the spec): `override` then names that key, not the whole table."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(message)
        self.key = key


def _describe(source: str | Path | None) -> str:
    return f" in {source}" if source else ""


def _shown(value: Any) -> str:
    """``repr(value)``, cut to 60 characters: an error stays one short line whatever the value."""
    text = repr(value)
    return text if len(text) <= 60 else f"{text[:57]}..."


def _coerce(value: Any, hint: Any, key: str, source: str | Path | None) -> Any:
    """Convert a TOML value to the field's declared type, or raise `ConfigError`."""
    origin = typing.get_origin(hint)
    where = f"key '{key}'{_describe(source)}"
    if hint is float or hint is int or hint is bool or hint is str:
        return _coerce_scalar(value, hint, where)
    if origin is tuple:
        return _coerce_tuple(value, hint, key, source, where)
    if origin in (typing.Union, types.UnionType):
        return _coerce_union(value, hint, key, source, where)
    if dataclasses.is_dataclass(hint) and isinstance(hint, type):
        if not isinstance(value, dict):
            raise ConfigError(f"{where}: expected a table")
        return build(hint, value, source, prefix=f"{key}.")  # an array of tables: a tuple of specs
    return value


def _coerce_scalar(value: Any, hint: type, where: str) -> Any:
    """`_coerce` for a ``float``, ``int``, ``bool`` or ``str`` field."""
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{where}: expected a number, got {_shown(value)}")
        try:
            return float(value) + 0.0  # + 0.0: a TOML -0.0 is 0 (numpy rejects a -0.0 spread)
        except OverflowError as exc:  # an integer beyond a float's range
            raise ConfigError(f"{where}: expected a number, got an integer too large for a float") from exc
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {_shown(value)}")
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where}: expected true or false, got {_shown(value)}")
        return value
    if not isinstance(value, str):
        raise ConfigError(f"{where}: expected a string, got {_shown(value)}")
    return value


def _coerce_tuple(value: Any, hint: Any, key: str, source: str | Path | None, where: str) -> tuple[Any, ...]:
    """`_coerce` for a ``tuple[X, ...]`` or fixed-length ``tuple[X, Y]`` field."""
    args = typing.get_args(hint)
    if not isinstance(value, list | tuple):
        raise ConfigError(f"{where}: expected an array, got {_shown(value)}")
    if len(args) == 2 and args[1] is Ellipsis:
        if dataclasses.is_dataclass(args[0]):  # an array of tables: name the item in errors
            return tuple(_coerce(v, args[0], f"{key}[{i}]", source) for i, v in enumerate(value))
        return tuple(_coerce(v, args[0], key, source) for v in value)
    if len(value) != len(args):
        raise ConfigError(f"{where}: expected {len(args)} values, got {len(value)}")
    return tuple(_coerce(v, a, key, source) for v, a in zip(value, args, strict=True))


def _coerce_union(value: Any, hint: Any, key: str, source: str | Path | None, where: str) -> Any:
    """`_coerce` for a ``X | Y`` (or ``X | None``) field: the first member that accepts ``value``."""
    args = [a for a in typing.get_args(hint) if a is not type(None)]
    if value is None and len(args) < len(typing.get_args(hint)):
        return None
    errors = []
    for arg in args:
        try:
            return _coerce(value, arg, key, source)
        except ConfigError as exc:
            errors.append(str(exc))
    raise ConfigError(errors[0] if errors else f"{where}: bad value {value!r}")


def override(spec: T, table: dict[str, Any], source: str | Path | None = None, prefix: str = "") -> T:
    """Return a copy of the frozen dataclass ``spec`` with the values of ``table`` applied.

    Nested dataclass fields take nested tables, and a ``tuple[Spec, ...]`` field an array of
    tables (``[[scenario.robots]]``; errors name the item, ``scenario.robots[1].x``). An unknown
    key raises `ConfigError` naming the key (dotted path) and ``source``; so does a value of the
    wrong type or one the spec's own validation rejects.
    """
    if not dataclasses.is_dataclass(spec) or isinstance(spec, type):
        raise TypeError("override needs a dataclass instance")
    hints = typing.get_type_hints(type(spec))
    fields = {f.name for f in dataclasses.fields(spec) if f.init}
    changes: dict[str, Any] = {}
    for key, value in table.items():
        path = f"{prefix}{key}"
        if key not in fields:
            known = ", ".join(sorted(fields))
            raise ConfigError(f"unknown key '{path}'{_describe(source)} (known: {known})")
        current = getattr(spec, key)
        if dataclasses.is_dataclass(current) and not isinstance(current, type):
            if not isinstance(value, dict):
                raise ConfigError(f"key '{path}'{_describe(source)}: expected a table")
            changes[key] = override(current, value, source, prefix=f"{path}.")
        else:
            changes[key] = _coerce(value, hints[key], path, source)
    try:
        return dataclasses.replace(spec, **changes)
    except ConfigError:
        raise
    except FieldValueError as exc:
        raise ConfigError(f"{prefix}{exc.key}{_describe(source)}: {exc}") from exc
    except (ValueError, TypeError) as exc:
        where = f"{prefix.rstrip('.')}{_describe(source)}" if prefix else str(source or "table")
        raise ConfigError(f"{where}: {exc}") from exc


def build(cls: type[T], table: dict[str, Any], source: str | Path | None = None, prefix: str = "") -> T:
    """A new ``cls`` (a frozen dataclass) from ``table``: `override` of its defaults, where a
    field without a default must be in the table (`ConfigError` naming the key otherwise)."""
    required = [f.name for f in dataclasses.fields(cls)  # type: ignore[arg-type]  # cls is a dataclass
                if f.init and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    missing = [name for name in required if name not in table]
    if missing:
        raise ConfigError(f"key '{prefix}{missing[0]}'{_describe(source)}: required")
    hints = typing.get_type_hints(cls)
    first = {name: _coerce(table[name], hints[name], f"{prefix}{name}", source) for name in required}
    try:
        base = cls(**first)
    except (ValueError, TypeError) as exc:
        raise ConfigError(f"{prefix.rstrip('.')}{_describe(source)}: {exc}") from exc
    return override(base, {k: v for k, v in table.items() if k not in first}, source, prefix)


def load_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file; anything but a readable UTF-8 TOML file of at most `MAX_FILE_BYTES`
    (a missing file, a directory, a binary file, a syntax error, nesting deeper than the
    parser's recursion limit) becomes a `ConfigError` naming the file."""
    path = Path(path)
    try:
        if path.is_dir():
            raise ConfigError(f"{path}: is a directory, not a TOML file")
        if path.exists() and not path.is_file():  # a FIFO or a device would block or never end
            raise ConfigError(f"{path}: not a regular file")
        with path.open("rb") as handle:
            data = handle.read(MAX_FILE_BYTES + 1)
    except ConfigError:
        raise
    except FileNotFoundError as exc:
        raise ConfigError(f"no such file: {path}") from exc
    except (OSError, ValueError) as exc:  # no permission, a name too long, a NUL in the name
        raise ConfigError(f"{path}: cannot read: {getattr(exc, 'strerror', None) or exc}") from exc
    if len(data) > MAX_FILE_BYTES:
        raise ConfigError(f"{path}: larger than {MAX_FILE_BYTES} bytes, not a config file")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: not UTF-8 text (byte {exc.start})") from exc
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from exc
    except RecursionError as exc:
        raise ConfigError(f"{path}: not valid TOML: nested too deeply") from exc


@dataclass(frozen=True, slots=True)
class Range:
    """The allowed values of a numeric spec field: finite, from ``low`` to ``high`` in ``unit``.

    ``low`` is excluded when ``open_low`` (a quantity that must be > 0). The bounds are the
    physically sensible ones, stated next to the field (`bounded`); anything outside them is a
    typo or an attack, not a robot, and would hand the physics engine an absurd number.
    """

    low: float
    high: float
    unit: str = ""
    open_low: bool = False

    def __contains__(self, value: object) -> bool:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        if isinstance(value, float) and not math.isfinite(value):
            return False
        above = value > self.low if self.open_low else value >= self.low
        return above and value <= self.high

    def __str__(self) -> str:
        unit = f" {self.unit}" if self.unit else ""
        low, high = (str(b) if isinstance(b, int) else f"{b:g}" for b in (self.low, self.high))
        return f"in {'(' if self.open_low else '['}{low}, {high}]{unit}"


def bounded(default: Any, low: float, high: float, unit: str = "", *, open_low: bool = False) -> Any:
    """A dataclass field with ``default`` whose value (each item, for a tuple) must lie in
    ``Range(low, high, unit, open_low)``; `check_ranges` enforces it in ``__post_init__``."""
    return dataclasses.field(default=default, metadata={"range": Range(low, high, unit, open_low)})


def check_ranges(spec: Any) -> None:
    """Raise ``ValueError("<key> must be in [low, high] unit, got <value>")`` for the first field
    of the dataclass instance ``spec`` declared with `bounded` whose value lies outside its range
    (NaN and ±inf lie outside every range)."""
    for item in dataclasses.fields(spec):
        allowed = item.metadata.get("range")
        if allowed is None:
            continue
        value = getattr(spec, item.name)
        values = value if isinstance(value, tuple) else (value,)
        require(all(v in allowed for v in values), f"{item.name} must be {allowed}, got {_shown(value)}")


def require(condition: bool, message: str) -> None:
    """Raise `ValueError(message)` unless ``condition``; used by specs' ``__post_init__``."""
    if not condition:
        raise ValueError(message)
