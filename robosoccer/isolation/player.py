"""`WorkerPlayer`: one robot's strategy in a worker process, as the runner sees it; `Worker`: the process.

A `WorkerPlayer` takes the same calls from `robosoccer.runner.Runner` as the runner's
`InProcessPlayer`: ``start_reset(info, rng)``, ``send(sense)``, then (after the runner has called
`Worker.flush` on every worker and waited) ``take()`` → the robot's `Command` or `Fault` for this
decision, ``close()``. The runner waits for every worker at once on their reply pipes
(``poll``), so workers think in parallel.

A `Worker` answers for one robot (the default: a fault that takes the process — a hang, a crash,
memory — costs only that robot) or for all the robots of one team with the same spec
(`Limits.per_team`, ``--worker-per team``: one process and one round trip per team and decision,
so faster, but such a fault costs the whole team, and the budget is for the team's whole answer).

How a worker's decision is judged (docs/isolation.md):

- its answer must be there `Limits.budget` wall seconds after its senses were handed over; each
  robot's answer is a `Command` (re-checked: ``Command(...)`` of the reply's fields) or the
  `Fault` the worker reported (its kind must be one of `FAULT_KINDS`);
- later: ``timeout`` (an overrun). The worker is then *busy*: it gets no new sense, and every
  decision until its late answer comes is the same ``timeout`` fault (one event); the late answer
  is dropped. A worker busy for `Limits.hang` seconds is killed, the robot idles for the rest;
- its reply pipe at EOF: the worker died, ``crash`` with its exit status or signal; a dead
  worker is not restarted, every later decision is that fault;
- ``__init__``/``reset`` must finish within `Limits.start` (else ``timeout``, the worker is
  killed); a failure there is every decision's fault of that robot.

A player in process (the registered baselines, or ``--trust``) is called directly: nothing can
stop a call in process, so it is timed and counted (an overrun is counted, the command is still
applied) but never cut short.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
import numpy as np

from robosoccer.command import Command, CommandError
from robosoccer.fault import CRASH, FAULT_KINDS, INVALID_COMMAND, TIMEOUT, Fault
from robosoccer.isolation.channel import COMMAND, DECIDE, FAULT, MAX_SLOTS, READY, RESET, Channel
from robosoccer.isolation.limits import Limits
from robosoccer.sense import MatchInfo, Sense

_ENCODE = msgspec.msgpack.Encoder().encode


@dataclass(slots=True)
class DecisionStats:
    """One player's decisions: how many, how long (wall s), how many over the budget."""

    decisions: int = 0
    """Decisions asked of it (a busy or failed worker's included)."""
    timed: int = 0
    """Decisions whose answer came (and was timed)."""
    overruns: int = 0
    """Decisions whose answer was not there within the budget (in process: took longer)."""
    total: float = 0.0
    longest: float = 0.0

    def note(self, seconds: float, budget: float) -> None:
        self.timed += 1
        self.total += seconds
        self.longest = max(self.longest, seconds)
        if seconds > budget:
            self.overruns += 1

    def merge(self, other: DecisionStats) -> None:
        self.decisions += other.decisions
        self.timed += other.timed
        self.overruns += other.overruns
        self.total += other.total
        self.longest = max(self.longest, other.longest)

    def to_json(self) -> dict[str, Any]:
        return {
            "decisions": self.decisions,
            "overruns": self.overruns,
            "max_decision_ms": round(self.longest * 1e3, 3),
            "mean_decision_ms": round(self.total / self.timed * 1e3, 4) if self.timed else None,
        }


def worker_environment() -> dict[str, str]:
    """The worker's environment: this one, this process's import path (so it resolves a spec as
    we do), and one thread for numerical libraries (a worker per robot on a small machine)."""
    env = dict(os.environ)
    paths = [os.path.abspath(p) if p else os.getcwd() for p in sys.path]
    env["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(paths))
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
        env.setdefault(name, "1")
    return env


def _death(status: int | None) -> Fault:
    """The ``crash`` fault of a worker that ended with ``status`` (a Popen return code)."""
    if status is None:
        return Fault(CRASH, "worker process ended")
    if status < 0:
        with contextlib.suppress(ValueError):
            return Fault(CRASH, f"worker process killed by {signal.Signals(-status).name}")
        return Fault(CRASH, f"worker process killed by signal {-status}")
    return Fault(CRASH, f"worker process exited with status {status}")


class Worker:
    """A worker process answering for the robots of its slots (see the module docstring)."""

    def __init__(self, spec: str, limits: Limits, labels: Sequence[str], log: Path | None) -> None:
        if not 1 <= len(labels) <= MAX_SLOTS:
            raise ValueError(f"a worker answers for 1 to {MAX_SLOTS} robots, not {len(labels)}")
        self.spec = spec
        self.limits = limits
        self.labels = tuple(labels)
        self.log = log
        self.slots = len(labels)
        self.stats = [DecisionStats() for _ in labels]
        self.channel = Channel()
        self.fd = self.channel.reply_r
        self.pending = False
        """A request is out and its answer is due (by `deadline`)."""
        self.deadline = 0.0
        self.failed: Fault | None = None
        """The fault of every decision from now on (the worker is dead, or was killed)."""
        self.slot_failed: list[Fault | None] = [None] * self.slots
        """Per slot: the fault of every decision of that robot (its ``__init__`` or ``reset`` failed)."""
        self._seq = 0
        self._sent_at = 0.0
        self._busy_since: float | None = None
        """Monotonic time of the request still unanswered after its deadline, or None."""
        self._offered: list[Any] = [None] * self.slots
        """This request's item per slot: a sense, or (info, rng) for a reset; None: not asked."""
        self._asked: list[int] = []
        """The slots the request out was for."""
        self._outcomes: list[Command | Fault | None] = [None] * self.slots
        self._overrun = Fault(TIMEOUT, f"no answer within the {limits.budget * 1e3:g} ms budget")
        self.process = self._spawn()

    def _spawn(self) -> subprocess.Popen[bytes]:
        memory_fd, request_r, reply_w = self.channel.child_fds()
        log_fd = -1
        if self.log is not None:
            log_fd = os.open(self.log, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        fds = (memory_fd, request_r, reply_w) + ((log_fd,) if log_fd >= 0 else ())
        label = self.labels[0] if self.slots == 1 else f"{self.labels[0]}..{self.labels[-1]}"
        argv = [
            sys.executable, "-m", "robosoccer.isolation.worker",
            "--fds", f"{memory_fd},{request_r},{reply_w}", "--log-fd", str(log_fd),
            "--memory", str(self.limits.memory_mib << 20), "--label", label, "--slots", str(self.slots), self.spec,
        ]
        try:
            process = subprocess.Popen(
                argv, stdin=subprocess.DEVNULL, stdout=log_fd if log_fd >= 0 else sys.stderr.fileno(),
                pass_fds=fds, env=worker_environment(), start_new_session=True,
            )
        finally:
            if log_fd >= 0:
                os.close(log_fd)
        self.channel.spawned()
        return process

    # -- a request: offered slot by slot, then sent at once --------------------------------

    def offer(self, slot: int, item: Any) -> None:
        """This request's sense (or reset) of ``slot``; `flush` sends them all."""
        self._offered[slot] = item

    def flush(self) -> None:
        """Send what was offered: a reset (the first request) or a decision's senses. A dead
        worker, a busy one (still on a request past its deadline) or a failed slot is not asked;
        its outcome is its fault at once."""
        offered, self._offered = self._offered, [None] * self.slots
        asked = [slot for slot, item in enumerate(offered) if item is not None]
        if not asked:
            return
        deciding = self._seq > 0
        if deciding:
            for slot in asked:
                self.stats[slot].decisions += 1
            if self.failed is None and self._busy_since is not None:
                self.wake()  # a late answer may have come meanwhile: then the worker is free again
                if self._busy_since is not None and time.monotonic() - self._busy_since >= self.limits.hang:
                    self.kill(self._overrun)
        if self.failed is not None or (deciding and self._busy_since is not None):
            fault = self.failed or self._overrun
            for slot in asked:
                self._outcomes[slot] = fault
                if fault is self._overrun:
                    self.stats[slot].overruns += 1
            return
        for slot in asked:
            failed = self.slot_failed[slot]
            self._outcomes[slot] = failed
            if failed is not None:
                offered[slot] = None
        self._asked = [slot for slot in asked if offered[slot] is not None]
        if not self._asked:
            return
        if deciding:
            self._request(DECIDE, _ENCODE(offered), self.limits.budget)
        else:
            self._request(RESET, pickle.dumps(offered, protocol=pickle.HIGHEST_PROTOCOL), self.limits.start)

    def _request(self, kind: int, payload: bytes, budget: float) -> None:
        self._seq += 1
        for slot in self._asked:
            self._outcomes[slot] = None
        self.pending = True
        self._sent_at = time.monotonic()
        self.deadline = self._sent_at + budget
        self.channel.send(self._seq, kind, payload)

    def wake(self) -> None:
        """Its reply pipe is readable (or may be): read the answers if they are the ones due."""
        woken = self.channel.woken()
        if woken is None:
            if self.failed is None:
                self.failed = _death(self._status())
            self._settle_all(self.failed)
            return
        if not woken or not self._asked:
            return
        replies = [self.channel.read_reply(slot) for slot in self._asked]
        if any(reply.seq != self._seq for reply in replies):
            return
        if self._busy_since is not None:  # the late answer: dropped, the worker is free again
            self._busy_since = None
            return
        if not self.pending:
            return
        elapsed = time.monotonic() - self._sent_at
        for slot, reply in zip(self._asked, replies, strict=True):
            if self._seq > 1:  # a decision (request 1 is the reset)
                self.stats[slot].note(elapsed, self.limits.budget)
            self._outcomes[slot] = self._judge(slot, reply.status, reply.fields, reply.kind, reply.detail)
        self.pending = False

    def _judge(
        self, slot: int, status: int, fields: tuple[int, float, float, int, float], kind: int, detail: str
    ) -> Command | Fault:
        """What a reply means (its fields come from the strategy's process: each is checked)."""
        if status == COMMAND:
            state, heading, speed, handler, kick = fields
            if handler not in (0, 1):
                return Fault.forged(f"handler must be a boolean, got {handler!r}")
            try:
                return Command(state, heading, speed, bool(handler), kick)
            except CommandError as exc:
                return Fault.forged(str(exc))
        if status == READY:
            return Command()
        if status == FAULT and 0 <= kind < len(FAULT_KINDS):
            fault = Fault(FAULT_KINDS[kind], detail)
            if self._seq == 1:  # __init__ or reset failed: every decision's fault
                self.slot_failed[slot] = fault
            return fault
        return Fault(INVALID_COMMAND, f"worker reply of unknown status {status}")

    def expire(self) -> None:
        """The deadline passed without the answers due."""
        self.wake()
        if not self.pending:
            return
        if self._seq == 1:  # __init__ or reset did not finish in time
            self.kill(Fault(TIMEOUT, f"__init__ and reset did not finish within {self.limits.start:g} s"))
            return
        for slot in self._asked:
            self.stats[slot].overruns += 1
        self._busy_since = self._sent_at
        self._settle_all(self._overrun)

    def _settle_all(self, outcome: Fault) -> None:
        for slot in self._asked:
            self._outcomes[slot] = outcome
        self.pending = False

    def take(self, slot: int) -> Command | Fault:
        """This decision's answer of ``slot`` (after `flush` and the runner's wait)."""
        outcome = self._outcomes[slot]
        assert outcome is not None, "send(), flush() and the runner's wait first"
        return outcome

    # -- the end --------------------------------------------------------------------------

    def _status(self) -> int | None:
        try:
            return self.process.wait(1.0)
        except subprocess.TimeoutExpired:
            return None

    def kill(self, fault: Fault) -> None:
        """End the worker for good; every later decision of its robots is ``fault``."""
        self.failed = fault
        with contextlib.suppress(ProcessLookupError):
            self.process.kill()
        self._settle_all(fault)
        self._busy_since = None

    def close(self) -> None:
        """EOF on its request pipe ends an idle worker; a busy one, or one still running after a
        short grace, is killed. Twice is fine."""
        self.channel.close()
        if self.pending or self._busy_since is not None:
            with contextlib.suppress(ProcessLookupError):
                self.process.kill()
        try:
            self.process.wait(0.5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()


class WorkerPlayer:
    """One robot's strategy in a `Worker`: its own (``worker`` None: a new one-robot worker), or
    slot ``slot`` of a team's."""

    def __init__(
        self, spec: str, limits: Limits, label: str, log: Path | None, *, worker: Worker | None = None, slot: int = 0
    ) -> None:
        self.worker = worker if worker is not None else Worker(spec, limits, [label], log)
        self.slot = slot
        self.spec = spec
        self.label = label
        self.log = log

    @property
    def fd(self) -> int:
        return self.worker.fd

    @property
    def pending(self) -> bool:
        return self.worker.pending

    @property
    def stats(self) -> DecisionStats:
        return self.worker.stats[self.slot]

    @property
    def process(self) -> subprocess.Popen[bytes]:
        return self.worker.process

    def start_reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        """Offer the worker this robot's reset (the runner flushes, then waits up to the start budget)."""
        self.worker.offer(self.slot, (info, rng))

    def send(self, sense: Sense) -> None:
        """Offer the worker this decision's sense (the runner flushes, then waits)."""
        self.worker.offer(self.slot, sense)

    def take(self) -> Command | Fault:
        """This decision's answer (after the runner's flush and wait)."""
        return self.worker.take(self.slot)

    def close(self) -> None:
        """End the worker (once all its robots' players are closed, that is at the first call)."""
        self.worker.close()
