"""`Policy`: a loaded ``policy.zip`` — observations in, box actions out, on one CPU thread.

A trained policy is PPO's Gaussian: `act` samples it with the caller's generator (the policy as
trained), or gives its mean with ``rng=None`` (deterministic; a policy whose mean never crosses a
hinge such as the kick's ``a[4] > 0`` kicks only when sampled)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from numpy.typing import NDArray

from robosoccer.learn.policy_file import load_policy


class Policy:
    """The actor of ``path``: `act` maps a batch of observations to box actions in [−1, 1]."""

    std: NDArray[np.float32]

    def __init__(self, path: str | Path) -> None:
        torch.set_num_threads(1)  # a small MLP: one thread answers fastest and shares the cores
        self.path = Path(path)
        self.actor, self.meta = load_policy(self.path)
        self.low = np.asarray(self.meta.observed_low, dtype=np.float32)
        self.high = np.asarray(self.meta.observed_high, dtype=np.float32)
        self.std = np.exp(np.asarray(self.meta.log_std, dtype=np.float32))

    @property
    def size(self) -> int:
        """Observation size."""
        return len(self.meta.observation_fields)

    def act(
        self, observations: NDArray[np.float32], rng: np.random.Generator | None = None, *, seen_range: bool = False
    ) -> NDArray[np.float32]:
        """Box actions for ``observations`` (n × size): samples of the Gaussian drawn from
        ``rng`` (one standard normal per number), or its mean without. With ``seen_range`` each
        field is first
        clipped into the range it took in training (`PolicyMeta.observed_low` / ``high``), so
        a policy playing outside its scenario (a referee mode, a clock, a score it never saw)
        is shown only values it was trained on."""
        if seen_range:
            observations = np.clip(observations, self.low, self.high)
        with torch.no_grad():
            out: NDArray[np.float32] = self.actor(torch.as_tensor(observations, dtype=torch.float32)).numpy()
        if rng is not None:
            out = out + self.std * rng.standard_normal(out.shape).astype(np.float32)
        return np.clip(out, -1.0, 1.0)
