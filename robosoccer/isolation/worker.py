"""The strategy worker: one robot's strategy (or one team's) in its own process
(``python -m robosoccer.isolation.worker``).

Started by `robosoccer.isolation.player.WorkerPlayer` with the descriptors of its `Channel`
(shared memory, request pipe, reply pipe) and, optionally, of the team's log file. In order:

1. stdout and stderr (file descriptors 1 and 2, so C code's output too) go to the log file, or
   both to stderr without one: the engine's stdout never sees a strategy's output;
2. ``faulthandler`` writes a crash's traceback there; the process asks the kernel for SIGKILL
   when its parent dies (Linux ``PR_SET_PDEATHSIG``), so even a hung strategy is no orphan;
3. its address space is limited to the memory budget (``resource.setrlimit(RLIMIT_AS)``): a
   bigger allocation raises `MemoryError` (the fault ``memory``);
4. the strategy of each of its ``--slots`` robots is made (``__init__``), then every request
   is answered slot by slot: ``reset`` → READY, each sense → the command or the fault
   (`robosoccer.runner.decide`), then one wake-up. Everything a strategy raises is its robot's
   fault, also `SystemExit` and `KeyboardInterrupt`: this process is in its own session, so a
   Ctrl-C at the terminal never reaches it. A failure in ``__init__`` or ``reset`` is that
   robot's answer to every later request.

It ends when the engine closes its end of the request pipe (EOF), or is killed.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import faulthandler
import os
import pickle
import resource
import signal
import sys

import msgspec

import strategies
from robosoccer.command import Command
from robosoccer.fault import FAULT_KINDS, Fault
from robosoccer.isolation.channel import COMMAND, DECIDE, FAULT, MAX_SLOTS, READY, RESET, WorkerEnd
from robosoccer.runner import decide
from robosoccer.sense import Sense

_PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:
    """SIGKILL this process when its parent dies (Linux); elsewhere the request pipe's EOF ends it."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        return


def _redirect_output(log_fd: int, label: str, spec: str) -> None:
    """Descriptors 1 and 2 to the log (or 1 to 2 without one); line-buffered Python streams."""
    if log_fd >= 0:
        os.dup2(log_fd, 1)
        os.dup2(log_fd, 2)
        os.close(log_fd)
    else:
        os.dup2(2, 1)
    sys.stdout = open(1, "w", buffering=1, encoding="utf-8", errors="replace", closefd=False)  # noqa: SIM115 - the process's stream
    sys.stderr = open(2, "w", buffering=1, encoding="utf-8", errors="replace", closefd=False)  # noqa: SIM115 - the process's stream
    print(f"== {label} (pid {os.getpid()}): {spec}", flush=True)


def _limit_memory(limit: int) -> None:
    """Address space at most ``limit`` bytes (0: no limit)."""
    if limit > 0:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def _fault_reply(end: WorkerEnd, seq: int, fault: Fault, slot: int) -> None:
    end.reply(seq, FAULT, kind=FAULT_KINDS.index(fault.kind), detail=fault.detail, slot=slot)


def _answer(end: WorkerEnd, seq: int, answer: Command | Fault, slot: int) -> None:
    if isinstance(answer, Fault):
        _fault_reply(end, seq, answer, slot)
        return
    fields = (answer.state, float(answer.heading_deg), float(answer.speed_rpm), int(answer.handler), float(answer.kick))
    end.reply(seq, COMMAND, fields, slot=slot)


def _make(spec: str) -> strategies.Strategy | Fault:
    try:
        return strategies.make(spec)
    except BaseException as exc:
        return Fault.raised(exc)


def serve(end: WorkerEnd, spec: str, slots: int = 1) -> None:
    """Make a strategy per slot and answer requests until the engine is gone (see the module
    docstring)."""
    made = [_make(spec) for _ in range(slots)]
    senses = msgspec.msgpack.Decoder(list[Sense | None])
    while (request := end.next_request()) is not None:
        seq, kind, payload = request
        if kind == RESET:
            for slot, item in enumerate(pickle.loads(payload)):  # the engine's own bytes
                strategy = made[slot] if slot < slots else Fault("strategy_error", "no such slot")
                if item is None:
                    continue
                if isinstance(strategy, Fault):
                    _fault_reply(end, seq, strategy, slot)
                    continue
                try:
                    strategy.reset(*item)
                except BaseException as exc:
                    made[slot] = Fault.raised(exc)
                    _fault_reply(end, seq, made[slot], slot)  # type: ignore[arg-type]
                    continue
                end.reply(seq, READY, slot=slot)
        elif kind == DECIDE:
            for slot, sense in enumerate(senses.decode(payload)[:slots]):
                if sense is None:
                    continue
                strategy = made[slot]
                if isinstance(strategy, Fault):
                    _fault_reply(end, seq, strategy, slot)
                    continue
                try:
                    answer = decide(strategy, sense)
                except BaseException as exc:
                    answer = Fault.raised(exc)
                _answer(end, seq, answer, slot)
        end.wake()


def main(argv: list[str] | None = None) -> int:
    """The worker's entry point (its arguments are set by `WorkerPlayer`, not by a person)."""
    parser = argparse.ArgumentParser(prog="robosoccer.isolation.worker")
    parser.add_argument("--fds", required=True, help="shared memory, request read end, reply write end")
    parser.add_argument("--log-fd", type=int, default=-1)
    parser.add_argument("--memory", type=int, default=0, help="address-space limit, bytes (0: none)")
    parser.add_argument("--label", default="strategy")
    parser.add_argument("--slots", type=int, default=1, help="robots this worker answers for")
    parser.add_argument("spec")
    args = parser.parse_args(argv)
    memory_fd, request_r, reply_w = (int(v) for v in args.fds.split(","))
    _redirect_output(args.log_fd, args.label, args.spec)
    faulthandler.enable()
    _die_with_parent()
    end = WorkerEnd(memory_fd, request_r, reply_w)
    _limit_memory(args.memory)
    with contextlib.suppress(BrokenPipeError):  # the engine is gone
        serve(end, args.spec, max(1, min(args.slots, MAX_SLOTS)))
    sys.stdout.flush()
    os._exit(0)  # no interpreter teardown: a strategy's atexit hooks or threads cannot hold it


if __name__ == "__main__":
    main()
