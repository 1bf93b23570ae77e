"""`Limits`: what a strategy outside the registered baselines may spend, and where it may write.

Typed, frozen, defaults in code; ``robosoccer play`` builds one from ``--trust``, ``--budget`` and
``--memory`` (docs/isolation.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Final

import strategies

DEFAULT_BUDGET_S: Final = 0.05
"""Default wall-clock budget of one decision, s: 2.5 decision periods at 50 Hz, about 500 times
what a baseline strategy needs here, and above the scheduling hiccups of a loaded 2-core machine."""
DEFAULT_START_S: Final = 5.0
"""Default wall-clock budget for a worker to start and run ``__init__`` and ``reset``, s."""
DEFAULT_MEMORY_MIB: Final = 1024
"""Default address-space limit of a worker, MiB (Python with numpy and a strategy is about 150)."""
HANG_FACTOR: Final = 20
"""A worker still busy this many budgets (at least `HANG_MIN_S`) after its request is ended
(SIGKILL): a strategy in an endless loop must not keep a core for the rest of the match."""
HANG_MIN_S: Final = 1.0


def is_baseline(spec: str) -> bool:
    """Whether ``spec`` names a registered strategy (``team``, ``chaser``, ``idle``) or a
    trained policy (``policy:FILE``): the project's own code, always called in process. A
    policy file is data, read by `robosoccer.learn.policy_file` without unpickling anything
    (``torch.load(weights_only=True)``), so it runs no stranger's code."""
    return spec in strategies.REGISTRY or spec.startswith(strategies.POLICY_PREFIX)


@dataclass(frozen=True, slots=True)
class Limits:
    """The limits of strategy workers (see docs/isolation.md for how an overrun is decided)."""

    budget: float = DEFAULT_BUDGET_S
    """Wall seconds from handing a worker its sense until its answer must be there."""
    start: float = DEFAULT_START_S
    """Wall seconds for a worker to start, import its strategy's class and run ``__init__`` and ``reset``."""
    memory_mib: int = DEFAULT_MEMORY_MIB
    """Address-space limit of each worker, MiB (``RLIMIT_AS``)."""
    trust: bool = False
    """Run every strategy in process (``--trust``): no budget, no memory limit, no log file, and a
    crash or ``os._exit`` of a strategy ends the match."""
    log_dir: Path = Path("records")
    """Folder of the strategies' log files (one per team, created only for isolated strategies)."""
    per_team: bool = False
    """One worker per team instead of per robot (``--worker-per team``; ``--transport local``):
    one process and one round trip per team and decision, so faster; but a fault that takes the
    process (a hang, a crash, memory) costs all the team's robots, and `budget` is for the whole
    team's answer."""

    def __post_init__(self) -> None:
        for name in ("budget", "start"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ValueError(f"the {name} budget must be a finite number of seconds > 0, got {value!r}")
        memory = self.memory_mib
        if isinstance(memory, bool) or not isinstance(memory, int) or not 64 <= memory <= 1 << 20:
            raise ValueError(f"the memory limit must be an integer from 64 to 1048576 MiB, got {self.memory_mib!r}")

    def isolates(self, spec: str) -> bool:
        """Whether ``spec`` runs in a worker process under these limits."""
        return not self.trust and not is_baseline(spec)

    @property
    def hang(self) -> float:
        """Wall seconds a worker may stay busy with one request before it is ended."""
        return max(HANG_MIN_S, HANG_FACTOR * self.budget)
