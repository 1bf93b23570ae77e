"""``policy:DIR/policy.zip``: a trained policy as a strategy, in any match, tournament or link.

`strategies.resolve` hands a ``policy:`` spec to `strategy_class`, which checks the file and the
``[rl]`` extra (a `StrategyError` naming ``pip install -e ".[rl]"`` without it) and returns a
`PolicyStrategy` subclass bound to the file: one instance per robot, as every strategy. Over
zenoh it is a main controller like any other (``robosoccer strategy --cyan policy:…``).

Each decision builds the observation the env builds (`robosoccer.env.observation.ObservationLayout`
of the robot's `Sense`, the same team frame and scaling) and samples the policy's Gaussian, as
it was trained, from the robot's own seeded generator (the ``rng`` of `reset`: the match's, so
a seed repeats the match), on one CPU thread (`robosoccer.learn.policy.Policy`, well under a
millisecond). Where a match differs from the scenario it was trained in:

- each observation field is clipped into the range it took in training (a referee mode, a clock
  or a score the policy never saw shows as the nearest it did see);
- the policy decides at its training rate: in a match deciding ``m`` times as often it decides
  every ``m``-th decision and repeats its command in between, as the robot's latch would hold it;
- while the referee stops play it sends state 0 (the referee holds every robot anyway);
- the match must have the team size it was trained for (`ValueError` at reset otherwise).
"""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar

import numpy as np

from robosoccer.command import STOP, Command
from robosoccer.env.action import BoxActions
from robosoccer.env.observation import ObservationLayout
from robosoccer.learn.extra import rl_message
from robosoccer.sense import MatchInfo, Sense
from strategies import StrategyError

_CLASSES: dict[Path, type[PolicyStrategy]] = {}
"""The strategy class of each policy file, by resolved path (one per process)."""
_LOADED: dict[Path, object] = {}
"""The loaded `Policy` of each file (shared by the robots that play it)."""


class PolicyStrategy:
    """One robot played by the policy in ``path`` (set on the subclass `strategy_class` makes)."""

    path: ClassVar[Path]

    def __init__(self) -> None:
        from robosoccer.learn.policy import Policy  # noqa: PLC0415  torch loads with the first policy

        policy = _LOADED.get(self.path)
        if policy is None:
            policy = _LOADED[self.path] = Policy(self.path)
        assert isinstance(policy, Policy)
        self.policy = policy
        self.layout: ObservationLayout | None = None
        self.actions = BoxActions()
        self.every = 1
        self.count = 0
        self.command: Command = STOP
        self.rng: np.random.Generator | None = None

    def reset(self, info: MatchInfo, rng: np.random.Generator) -> None:
        self.rng = rng
        meta = self.policy.meta
        if info.team_size != meta.team_size:
            raise ValueError(
                f"policy {self.path} was trained for {meta.team_size} robot(s) a side; this match has {info.team_size}"
            )
        self.layout = ObservationLayout(info.team_size, info.pitch_length, meta.half_duration)
        self.every = max(1, round(info.decision_hz / meta.decision_hz))
        self.count = 0
        self.command = STOP

    def decide(self, sense: Sense) -> Command:
        layout = self.layout
        assert layout is not None, "reset() first"
        if sense.referee.stopped:
            self.count = 0
            self.command = STOP
            return STOP
        if self.count % self.every == 0:
            action = self.policy.act(layout.rows([sense]), self.rng, seen_range=True)[0]
            self.command, _ = self.actions.decode(action)
        self.count += 1
        return self.command


def strategy_class(spec: str, path: str) -> type[PolicyStrategy]:
    """The `PolicyStrategy` subclass for the policy file ``path`` (`StrategyError` if there is
    no such file, it is not a policy, or the ``[rl]`` extra is missing)."""
    file = Path(path).expanduser().resolve()
    if not file.is_file():
        raise StrategyError(f"strategy '{spec}': no policy file {path} (looked at {file})")
    message = rl_message(f"strategy '{spec}'")
    if message is not None:
        raise StrategyError(message)
    cls = _CLASSES.get(file)
    if cls is None:
        from robosoccer.learn.policy_file import PolicyFileError, load_policy  # noqa: PLC0415  torch

        try:
            load_policy(file)
        except PolicyFileError as exc:
            raise StrategyError(f"strategy '{spec}': {exc}") from None
        cls = _CLASSES[file] = type(f"Policy_{file.stem}", (PolicyStrategy,), {"path": file})
    return cls
