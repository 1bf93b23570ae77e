"""The ``policy.zip`` format: a trained actor's weights and what it was trained on.

A zip with two members, read without unpickling anything foreign:

``policy.json``
    `PolicyMeta`: the format tag, the scenario, the team size, pitch length and half duration
    the observations were scaled for, the decision rate, the observation field names, the
    actor's hidden layer sizes and activation, the log standard deviation of its Gaussian per
    box number (``log_std``), the range each observation field took in training
    (``observed_low`` / ``observed_high``), and the training steps.
``weights.pt``
    the actor's `torch.nn.Sequential` state dict (Linear, activation, …, Linear to the five box
    numbers), loaded with ``torch.load(weights_only=True)``.

The actor is the mean of PPO's Gaussian, ``log_std`` its spread: a sample (or, deterministic,
the mean), clipped into [−1, 1], is the box action (`robosoccer.env.action.BoxActions`).
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import torch
from torch import nn

FORMAT = "robosoccer-policy/1"
ACTIVATIONS: dict[str, type[nn.Module]] = {"tanh": nn.Tanh, "relu": nn.ReLU}
ACTION_SIZE = 5
"""The box action's numbers (state, heading, speed, handler, kick)."""


class PolicyFileError(ValueError):
    """A file that is not a readable policy.zip; the message names the file."""


@dataclass(frozen=True, slots=True)
class PolicyMeta:
    """What a policy was trained on (see the module docstring)."""

    scenario: str
    team_size: int
    pitch_length: float
    """m"""
    half_duration: float
    """s: the scale of the observation's ``referee.clock``."""
    decision_hz: int
    observation_fields: tuple[str, ...]
    hidden: tuple[int, ...]
    activation: str
    log_std: tuple[float, ...]
    """The Gaussian's log standard deviation per box number."""
    observed_low: tuple[float, ...]
    observed_high: tuple[float, ...]
    steps: int
    format: str = FORMAT


def build_actor(size: int, hidden: tuple[int, ...], activation: str) -> nn.Sequential:
    """The actor network: ``size`` observations → hidden layers → the five box numbers."""
    layers: list[nn.Module] = []
    width = size
    for h in hidden:
        layers += [nn.Linear(width, h), ACTIVATIONS[activation]()]
        width = h
    layers.append(nn.Linear(width, ACTION_SIZE))
    return nn.Sequential(*layers)


def save_policy(path: Path, actor: nn.Sequential, meta: PolicyMeta) -> None:
    """Write ``policy.zip`` at ``path`` (through ``path.partial``, renamed when complete)."""
    weights = io.BytesIO()
    torch.save(actor.state_dict(), weights)
    partial = path.with_name(path.name + ".partial")
    with zipfile.ZipFile(partial, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("policy.json", json.dumps(asdict(meta), indent=1))
        archive.writestr("weights.pt", weights.getvalue())
    partial.replace(path)


def load_policy(path: str | Path) -> tuple[nn.Sequential, PolicyMeta]:
    """The actor (in eval mode) and its `PolicyMeta`; `PolicyFileError` naming the file."""
    path = Path(path)
    try:
        with zipfile.ZipFile(path) as archive:
            table: dict[str, Any] = json.loads(archive.read("policy.json"))
            weights = archive.read("weights.pt")
    except (OSError, KeyError, zipfile.BadZipFile, json.JSONDecodeError) as exc:
        raise PolicyFileError(f"{path}: not a robosoccer policy.zip ({exc})") from None
    if table.get("format") != FORMAT:
        raise PolicyFileError(f"{path}: format {table.get('format')!r}, expected {FORMAT!r}")
    try:
        meta = PolicyMeta(**{k: tuple(v) if isinstance(v, list) else v for k, v in table.items()})  # type: ignore[arg-type]  # checked by the dataclass's arity, the values by use below
        actor = build_actor(len(meta.observation_fields), meta.hidden, meta.activation)
        actor.load_state_dict(torch.load(io.BytesIO(weights), weights_only=True))
    except (TypeError, KeyError, RuntimeError, ValueError) as exc:
        raise PolicyFileError(f"{path}: a damaged policy ({type(exc).__name__}: {exc})") from None
    actor.eval()
    return actor, meta
