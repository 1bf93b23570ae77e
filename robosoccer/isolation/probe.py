"""`probe`: resolve a user's strategy spec in a throw-away process, never in the simulator's.

Resolving a spec imports its module, and a module's body is the stranger's code too: it may
raise, but it may also call ``os._exit``, loop for ever, segfault or eat memory. A spec that
will run in workers is therefore checked by ``python -m robosoccer.isolation.probe SPEC`` with
the workers' environment and memory limit, and the start budget (`Limits.start`, at least
`PROBE_MIN_S`): the probe imports it,
checks the class (`strategies.resolve`), writes its verdict on a pipe of its own (so what the
module prints, which goes to the simulator's stderr, cannot pass for a verdict) and ends.
`probe` turns anything but "ok" into one `strategies.StrategyError` line, so ``play`` exits 2
before any file is touched, whatever the module does when it loads. Registered baselines and
``--trust`` specs are resolved in process as before.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import resource
import signal
import subprocess
import sys

import strategies
from robosoccer.isolation.player import worker_environment
from strategies import StrategyError

PROBE_MIN_S = 15.0
"""Least wall time a probe gets, s: it starts an interpreter and imports numpy and the project
before the module, which on a loaded 2-core machine can take longer than a tight ``--start-budget``
(the budget of a worker's ``__init__`` and ``reset``, which is judged after those imports)."""

_OK = b"ok"
_ERROR = b"error:"


def probe(spec: str, memory_mib: int, budget: float) -> None:
    """`StrategyError` unless ``spec`` resolves in a fresh process within ``budget`` wall seconds
    (at least `PROBE_MIN_S`) and ``memory_mib`` MiB of address space."""
    budget = max(budget, PROBE_MIN_S)
    verdict_r, verdict_w = os.pipe()
    try:
        process = subprocess.Popen(
            [sys.executable, "-m", "robosoccer.isolation.probe", "--fd", str(verdict_w),
             "--memory", str(memory_mib << 20), spec],
            stdin=subprocess.DEVNULL, stdout=2, pass_fds=(verdict_w,),  # its prints: to our stderr (fd 2)
            env=worker_environment(), start_new_session=True,
        )
    finally:
        os.close(verdict_w)
    try:
        try:
            status = process.wait(budget)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
            raise StrategyError(
                f"strategy '{spec}': loading it did not finish within {budget:g} s"
            ) from None
        verdict = _read_all(verdict_r)
    finally:
        os.close(verdict_r)
    if status == 0 and verdict == _OK:
        return
    if verdict.startswith(_ERROR):
        raise StrategyError(verdict[len(_ERROR):].decode("utf-8", "replace"))
    raise StrategyError(f"strategy '{spec}': loading it ended its process ({_ending(status)})")


def _read_all(fd: int) -> bytes:
    chunks = []
    while chunk := os.read(fd, 65536):
        chunks.append(chunk)
    return b"".join(chunks)


def _ending(status: int) -> str:
    if status < 0:
        with contextlib.suppress(ValueError):
            return f"killed by {signal.Signals(-status).name}"
        return f"killed by signal {-status}"
    return f"exit status {status}"


def main(argv: list[str] | None = None) -> int:
    """The probe process (its arguments are set by `probe`, not by a person)."""
    parser = argparse.ArgumentParser(prog="robosoccer.isolation.probe")
    parser.add_argument("--fd", type=int, required=True, help="the verdict pipe's write end")
    parser.add_argument("--memory", type=int, default=0, help="address-space limit, bytes (0: none)")
    parser.add_argument("spec")
    args = parser.parse_args(argv)
    if args.memory > 0:
        resource.setrlimit(resource.RLIMIT_AS, (args.memory, args.memory))
    try:
        strategies.resolve(args.spec)
        verdict = _OK
    except StrategyError as exc:
        verdict = _ERROR + str(exc).encode("utf-8", "replace")
    except BaseException as exc:
        verdict = _ERROR + f"strategy '{args.spec}': loading it failed: {type(exc).__name__}".encode()
    with contextlib.suppress(OSError):
        os.write(args.fd, verdict)
    sys.stdout.flush()
    os._exit(0)  # no teardown: the module's atexit hooks or threads cannot hold the probe


if __name__ == "__main__":
    main()
