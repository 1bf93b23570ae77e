"""`Channel`: the engine's line to one strategy worker — shared memory plus two pipes.

One anonymous shared-memory file (``memfd``, mapped by both processes; nothing is named, so a
killed engine leaves nothing behind in ``/dev/shm``) holds two areas:

    request   offset 0                              header ``<QBI`` (seq, kind, payload length),
                                                    payload at 16
    reply i   offset `REQUEST_BYTES` + i·`SLOT_BYTES` ``<QBqddBdBH`` (seq, status, state, heading_deg,
                                                    speed_rpm, handler, kick, fault kind, detail
                                                    length), detail (UTF-8) after

A worker holds the strategies of one robot (the default) or of a whole team (``--worker-per
team``): robot i of the worker answers in reply slot i, and one wake-up byte says that every
slot asked has its answer.

Two pipes carry only wake-ups, one byte each: engine → worker "a request is there", worker →
engine "a reply is there". A blocked ``read``/``poll`` costs no CPU (no spin loop: the machine
may have two cores for everything), and a pipe says when its other end is gone: the worker reads
EOF when the engine exits (and ends), the engine sees EOF when the worker dies (``os._exit``, a
segfault, SIGKILL) at once, not after a timeout.

Direction matters for trust. Requests (engine → worker) are the engine's own bytes: a sense in
msgpack, a reset as a pickle (`MatchInfo` and the seeded generator). Replies come from the
strategy's process, which can write anything into the mapping; `read_reply` therefore parses
a fixed-size struct, never unpickles, and what it returns is re-checked by the engine (`Command`'s
constructor, `Fault`'s kinds). The engine reads the reply area only after a wake-up byte, so an
honest worker is never read half-written.
"""

from __future__ import annotations

import contextlib
import mmap
import os
import struct
import tempfile
from dataclasses import dataclass
from typing import Final

REQUEST_BYTES: Final = 1 << 16
"""Size of the request area, bytes (an 11 v 11 sense is about 1.5 kB)."""
SLOT_BYTES: Final = 1 << 10
"""Size of one robot's reply slot, bytes."""
MAX_SLOTS: Final = 11
"""Most robots one worker answers for (a team of 11)."""
SIZE: Final = REQUEST_BYTES + MAX_SLOTS * SLOT_BYTES
REQUEST = struct.Struct("<QBI")
"""Request header: seq, kind (`RESET` or `DECIDE`), payload length."""
REQUEST_PAYLOAD: Final = 16
"""Offset of a request's payload, bytes."""
REPLY = struct.Struct("<QBqddBdBH")
"""Reply: seq, status, state, heading_deg, speed_rpm, handler, kick, fault kind index, detail length."""
MAX_DETAIL_BYTES: Final = SLOT_BYTES - REPLY.size
"""Longest fault detail a reply carries, bytes."""

RESET: Final = 1
"""Request: reset the strategies; payload = pickle of a list, per slot, of (`MatchInfo`,
`numpy.random.Generator`), or None for a slot not to reset (its strategy failed to start)."""
DECIDE: Final = 2
"""Request: decide; payload = msgpack of a list, per slot, of the `Sense` (None: not asked)."""

READY: Final = 1
"""Reply status: the strategy is made and reset."""
COMMAND: Final = 2
"""Reply status: the fields hold the strategy's command."""
FAULT: Final = 3
"""Reply status: the fault kind (index into `robosoccer.fault.FAULT_KINDS`) and detail say what failed."""


@dataclass(frozen=True, slots=True)
class Reply:
    """A reply as read from the mapping (untrusted: the caller checks every field)."""

    seq: int
    status: int
    fields: tuple[int, float, float, int, float]
    """state, heading_deg, speed_rpm, handler, kick as packed."""
    kind: int
    detail: str


def shared_file() -> int:
    """A file descriptor of `SIZE` bytes of anonymous shared memory (``memfd`` where the system
    has it, else an unlinked temporary file)."""
    if hasattr(os, "memfd_create"):
        fd = os.memfd_create("robosoccer-worker", 0)
    else:  # pragma: no cover - not Linux
        fd, name = tempfile.mkstemp(prefix="robosoccer-worker-")
        os.unlink(name)
    os.ftruncate(fd, SIZE)
    return fd


class Channel:
    """The engine's end: it writes requests and reads replies; `child_fds` go to the worker."""

    def __init__(self) -> None:
        self.memory_fd = shared_file()
        self.view = mmap.mmap(self.memory_fd, SIZE)
        self.request_r, self.request_w = os.pipe()
        self.reply_r, self.reply_w = os.pipe()
        os.set_blocking(self.reply_r, False)
        os.set_blocking(self.request_w, False)
        self.closed = False

    def child_fds(self) -> tuple[int, int, int]:
        """(shared memory, request read end, reply write end): what the worker inherits."""
        return self.memory_fd, self.request_r, self.reply_w

    def spawned(self) -> None:
        """The worker has its copies: close the engine's copies of the worker's ends, so the
        engine sees EOF on the reply pipe when the worker dies."""
        for fd in (self.memory_fd, self.request_r, self.reply_w):
            os.close(fd)

    def send(self, seq: int, kind: int, payload: bytes) -> None:
        """Write a request and wake the worker (`ValueError` if it does not fit)."""
        if len(payload) > REQUEST_BYTES - REQUEST_PAYLOAD:
            raise ValueError(f"request of {len(payload)} bytes does not fit the {REQUEST_BYTES}-byte area")
        view = self.view
        view[REQUEST_PAYLOAD:REQUEST_PAYLOAD + len(payload)] = payload
        REQUEST.pack_into(view, 0, seq, kind, len(payload))
        with contextlib.suppress(BlockingIOError, BrokenPipeError):  # a dead worker is seen on the reply pipe
            os.write(self.request_w, b"\x01")

    def woken(self) -> bool | None:
        """Consume wake-up bytes without blocking: True if any came, False if none, None if the
        worker's end is closed (it died) and nothing more is left."""
        try:
            data = os.read(self.reply_r, 4096)
        except BlockingIOError:
            return False
        return True if data else None

    def read_reply(self, slot: int = 0) -> Reply:
        """Reply slot ``slot`` as it is now (see the module docstring: untrusted)."""
        view = self.view
        offset = REQUEST_BYTES + slot * SLOT_BYTES
        seq, status, state, heading, speed, handler, kick, kind, length = REPLY.unpack_from(view, offset)
        start = offset + REPLY.size
        raw = bytes(view[start:start + min(length, MAX_DETAIL_BYTES)])
        return Reply(seq, status, (state, heading, speed, handler, kick), kind, raw.decode("utf-8", "replace"))

    def close(self) -> None:
        """Close the engine's pipe ends and the mapping (the worker then reads EOF). Twice is fine."""
        if self.closed:
            return
        self.closed = True
        for fd in (self.request_w, self.reply_r):
            with contextlib.suppress(OSError):
                os.close(fd)
        with contextlib.suppress(BufferError, ValueError):
            self.view.close()


class WorkerEnd:
    """The worker's end of a `Channel`, built from the inherited descriptors."""

    def __init__(self, memory_fd: int, request_r: int, reply_w: int) -> None:
        self.view = mmap.mmap(memory_fd, SIZE)
        os.close(memory_fd)
        self.request_r = request_r
        self.reply_w = reply_w

    def next_request(self) -> tuple[int, int, bytes] | None:
        """Block until a request comes: (seq, kind, payload), or None once the engine is gone."""
        if not os.read(self.request_r, 1):
            return None
        seq, kind, length = REQUEST.unpack_from(self.view, 0)
        start = REQUEST_PAYLOAD
        return seq, kind, bytes(self.view[start:start + min(length, REQUEST_BYTES - start)])

    def reply(
        self,
        seq: int,
        status: int,
        fields: tuple[int, float, float, int, float] = (0, 0.0, 0.0, 0, 0.0),
        *,
        kind: int = 0,
        detail: str = "",
        slot: int = 0,
    ) -> None:
        """Write reply slot ``slot`` (the engine reads it after `wake`)."""
        raw = detail.encode("utf-8", "replace")[:MAX_DETAIL_BYTES]
        view = self.view
        offset = REQUEST_BYTES + slot * SLOT_BYTES
        start = offset + REPLY.size
        view[start:start + len(raw)] = raw
        REPLY.pack_into(view, offset, seq, status, *fields, kind, len(raw))

    def wake(self) -> None:
        """Every slot asked has its reply: wake the engine (`BrokenPipeError` if it is gone)."""
        os.write(self.reply_w, b"\x01")
