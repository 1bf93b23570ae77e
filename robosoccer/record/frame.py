"""The record file layout: the magic, the frame, and the plain values a frame may carry.

Layout (integers little-endian)::

    byte 0    magic, 8 bytes: b"RSREC" + format version (one byte, now 1) + b"\\n\\0"
    byte 8    frame, frame, frame, ...
    frame     u32 payload length (bytes) | u32 CRC-32 of the payload (zlib.crc32) | payload
    payload   msgpack map encoded by msgspec: {"k": kind, ...fields}

The newline and NUL in the magic, as in PNG's signature, expose a file mangled by a text-mode
copy and keep text tools from taking a record for text. The version byte in the magic lets a
reader refuse an unknown layout before it parses a frame.

A frame's length comes first so a reader can skip or reject it before reading it; the checksum
covers only the payload, so a damaged length field shows either as a checksum mismatch or as a
frame running past the end of the file. No payload exceeds `MAX_FRAME_BYTES`: a larger length
field is damage, and the reader rejects it without allocating the memory it claims.

Payload values are *plain*: ``None``, ``bool``, ``int`` (−2⁶³ … 2⁶⁴−1), ``float``, ``str``,
``bytes`` and lists and str-keyed dicts of them. `plain` converts the rest that has an obvious
plain form (tuples, dataclasses, numpy scalars and arrays, str/int/float subclasses such as
enums) and rejects everything else. Every float is written as msgpack float64, so it reads back
bit for bit, −0.0, subnormals and ±inf included. NaN is rejected with `ValueError`: it never
compares equal to itself, so a NaN in a stored world state would make ``replay --verify`` fail
on every run or, if compared by bits, hide which value went wrong; in a simulator it is a bug
to catch where it is written. Dict keys are encoded in sorted order, so a record's bytes (and
its SHA-256) depend only on its content, not on the order a dict was built in.
"""

from __future__ import annotations

import dataclasses
import math
import struct
import zlib
from collections.abc import Mapping
from typing import Any

import msgspec
import numpy as np

FORMAT_VERSION = 1
"""Version of the layout above; stored in the magic and in the header entry."""

MAGIC_PREFIX = b"RSREC"
"""The first five bytes of every record, whatever its version."""

MAGIC = MAGIC_PREFIX + bytes([FORMAT_VERSION]) + b"\n\0"
"""The 8 bytes a version-1 record starts with."""

FRAME_HEAD = struct.Struct("<II")
"""Frame head: payload length in bytes, CRC-32 of the payload; 8 bytes, little-endian."""

MAX_FRAME_BYTES = 64 * 1024 * 1024
"""Largest payload, bytes (64 MiB). Bigger length fields are damage; the writer refuses them."""

MAX_SEED = (1 << 64) - 1
"""Largest seed a header holds (msgpack's largest unsigned integer); seeds are 0 … MAX_SEED."""

KIND_KEY = "k"
"""Payload key holding the entry's kind (a str)."""

Entry = dict[str, Any]
"""One decoded frame: ``{"k": kind, ...fields}`` with plain values."""

_INT_MIN = -(1 << 63)
_INT_MAX = (1 << 64) - 1
_ENCODER = msgspec.msgpack.Encoder(order="deterministic")
_DECODER = msgspec.msgpack.Decoder()


class RecordError(Exception):
    """A file is not a readable record (bad magic, unknown version) or a writer was misused."""


class RecordPathError(RecordError):
    """A path a record (or a replay output) cannot be written to; the message says what it is and why."""


class RecordWriteError(RecordError):
    """Writing a record failed (a full disk, a lost device): where, and what was kept.

    ``path`` is the file holding the record so far; its first ``kept_bytes`` bytes are the magic
    and ``entries`` whole entries after the header (the writer cuts a partly written frame off),
    so it reads as "truncated" at byte ``kept_bytes``.
    """

    def __init__(self, path: str, kept_bytes: int, entries: int, cause: OSError) -> None:
        reason = cause.strerror or str(cause)
        super().__init__(
            f"writing the record failed at byte {kept_bytes} ({reason}); "
            f"the {entries} entries written before it are kept in {path}"
        )
        self.path = path
        self.kept_bytes = kept_bytes
        self.entries = entries
        self.cause = cause


class _UnfitError(Exception):
    """A value has no plain form; ``where`` collects the path to it while unwinding."""

    def __init__(self, problem: str, error: type[Exception]) -> None:
        super().__init__(problem)
        self.problem = problem
        self.error = error
        self.where: list[str] = []


def plain(value: Any, name: str = "value") -> Any:
    """Return ``value`` as plain data (see module docstring): what the reader will give back.

    Raises `ValueError` for NaN or an int msgpack cannot hold, `TypeError` for a value with no
    plain form or a non-str dict key; the message names the path, e.g. ``state.robots[2].x``.
    """
    try:
        return _plain(value)
    except _UnfitError as exc:
        path = name + "".join(reversed(exc.where))
        raise exc.error(f"{path}: {exc.problem}") from None


_FIELD_NAMES: dict[type, tuple[str, ...]] = {}
"""The field names of each dataclass `_plain` has met (``dataclasses.fields`` is slow)."""


def _nan() -> _UnfitError:
    return _UnfitError("NaN cannot be recorded (it never equals itself, so replay could not verify it)", ValueError)


def _plain(value: Any) -> Any:  # noqa: PLR0911 - one return per plain type reads as a table
    kind = type(value)
    if kind is float:
        if math.isnan(value):
            raise _nan()
        return value
    if kind is str or kind is bool or value is None or kind is bytes:
        return value
    if kind is int:
        if not _INT_MIN <= value <= _INT_MAX:
            raise _UnfitError(f"integer {value} does not fit msgpack's 64 bits", ValueError)
        return value
    if kind is list or kind is tuple or (kind is not dict and isinstance(value, list | tuple)):
        items: list[Any] = []
        append = items.append
        for index, item in enumerate(value):
            if type(item) is float and not math.isnan(item):  # the common case (a record is mostly floats), inline
                append(item)
                continue
            try:
                append(_plain(item))
            except _UnfitError as exc:
                exc.where.append(f"[{index}]")
                raise
        return items
    if kind is dict or isinstance(value, Mapping):
        out: dict[str, Any] = {}
        for raw_key, item in value.items():
            key = raw_key
            if type(key) is not str:
                if not isinstance(key, str):
                    raise _UnfitError(f"dict key {key!r} is not a str", TypeError)
                key = str.__str__(key)
            if type(item) is float and not math.isnan(item):
                out[key] = item
                continue
            try:
                out[key] = _plain(item)
            except _UnfitError as exc:
                exc.where.append(f".{key}")
                raise
        return out
    names = _FIELD_NAMES.get(kind)
    if names is None and dataclasses.is_dataclass(value) and not isinstance(value, type):
        names = _FIELD_NAMES[kind] = tuple(field.name for field in dataclasses.fields(value))
    if names is not None:
        return _plain({name: getattr(value, name) for name in names})
    if isinstance(value, str):
        return str.__str__(value)
    if isinstance(value, int):
        return _plain(int(value))
    if isinstance(value, float):
        return _plain(float(value))
    if isinstance(value, np.ndarray | np.generic):
        return _plain(value.tolist())
    if isinstance(value, bytearray | memoryview):
        return bytes(value)
    raise _UnfitError(f"{kind.__name__} has no plain form (use dicts, lists, str, int, float, bool, None)", TypeError)


def encode_frame(entry: Entry) -> bytes:
    """Return the whole frame (head and payload) for an already-plain ``entry``.

    Raises `ValueError` if the payload would exceed `MAX_FRAME_BYTES`.
    """
    payload = _ENCODER.encode(entry)
    if len(payload) > MAX_FRAME_BYTES:
        raise ValueError(f"entry of {len(payload)} bytes exceeds the {MAX_FRAME_BYTES}-byte frame limit")
    return FRAME_HEAD.pack(len(payload), zlib.crc32(payload)) + payload


def decode_payload(payload: bytes) -> Entry | str:
    """Return the entry a checksummed payload holds, or a str saying why it is not one."""
    try:
        entry = _DECODER.decode(payload)
    except msgspec.DecodeError as exc:
        return f"payload is not msgpack ({exc})"
    if not isinstance(entry, dict) or not isinstance(entry.get(KIND_KEY), str):
        return f"payload is not an entry map with a str {KIND_KEY!r} key"
    return entry
