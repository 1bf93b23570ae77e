"""Shared by the learning tests: skip without the [rl] extra, run the CLI, make a policy file."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
"""The project root: the CLI runs from there, as `python -m` would be run by a user."""

HAS_RL = all(importlib.util.find_spec(name) is not None for name in ("torch", "stable_baselines3"))
needs_rl = pytest.mark.skipif(not HAS_RL, reason='torch / stable-baselines3 not importable: pip install -e ".[rl]"')

WITHOUT_RL = (
    "import sys; sys.modules['torch'] = None; sys.modules['stable_baselines3'] = None; "
    "from robosoccer.cli import main; sys.exit(main(sys.argv[1:]))"
)
"""A Python program that runs the CLI with the [rl] extra unimportable (as if not installed)."""


def robosoccer(*args: str, cwd: Path = ROOT, rl: bool = True, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """``robosoccer ARGS`` in a subprocess; with ``rl=False`` as if the extra were missing."""
    command = [sys.executable, "-m", "robosoccer.cli", *args] if rl else [sys.executable, "-c", WITHOUT_RL, *args]
    return subprocess.run(command, capture_output=True, text=True, cwd=cwd, timeout=timeout, check=False)


def random_policy(path: Path, scenario: str = "academy/empty_goal", seed: int = 0) -> Path:
    """A policy.zip with a seeded random actor for ``scenario`` (its full observation bounds as
    the seen range), written as `robosoccer train` writes one."""
    import torch

    from robosoccer.env import parallel_env
    from robosoccer.learn.policy_file import PolicyMeta, build_actor, save_policy

    env = parallel_env(match=scenario, action_format="box")
    layout = env.observation_layout
    torch.manual_seed(seed)
    actor = build_actor(layout.size, (16,), "tanh")
    meta = PolicyMeta(
        scenario=scenario, team_size=env.config.players, pitch_length=env.config.pitch_spec().length,
        half_duration=env.config.rules.half_duration, decision_hz=env.config.rates.decision_hz,
        observation_fields=tuple(f.name for f in layout.fields), hidden=(16,), activation="tanh", log_std=(-1.0,) * 5,
        observed_low=tuple(float(v) for v in layout.low), observed_high=tuple(float(v) for v in layout.high), steps=0,
    )
    save_policy(path, actor, meta)
    return path
