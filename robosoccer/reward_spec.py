"""`RewardSpec`: the weights of the env's reward terms, their presets, and the ``reward`` text.

Configuration only, like `robosoccer.perception_spec`: a scenario's match file states its
weights in ``[scenario.reward]`` and the env's ``reward`` argument names a preset, lists terms
or passes a `RewardSpec`; `robosoccer.env.reward` computes the terms. The terms (dimensionless
weights; see `robosoccer.env.reward` for the exact definitions):

``goal`` (term ``goals``; ``scoring`` in a term list, as Google Research Football names it)
    ±1 per goal for / against. Zero-sum.
``ball_progress``
    per half pitch length the ball advances toward the opponents' goal. Zero-sum.
``possession``
    per second of sole possession (IR sensors), negative while only the opponents hold it. Zero-sum.
``checkpoints``
    Google Research Football's checkpoint reward: the weight is the total of ten distance bands
    to the opponents' goal, each paid once per episode while the team controls the ball (0.1
    each at weight 1), all unpaid ones at a goal. The team's own (not zero-sum).
``ball_approach``
    per half pitch length the team's nearest robot comes closer to the ball (negative when it
    falls back): potential-based shaping, so it sums to the change of that distance over the
    episode. The team's own (not zero-sum).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from robosoccer.config import bounded, check_ranges

WEIGHT_BOUND = 1000.0
"""Largest |weight|: rewards are of order 1, a weight of thousands is a typo."""


@dataclass(frozen=True, slots=True)
class RewardSpec:
    """Weights of the reward terms (dimensionless; 0 switches a term off)."""

    goal: float = bounded(1.0, -WEIGHT_BOUND, WEIGHT_BOUND)
    """Per goal for (+) or against (−)."""
    ball_progress: float = bounded(0.0, -WEIGHT_BOUND, WEIGHT_BOUND)
    """Per half pitch length the ball advances toward the opponents' goal."""
    possession: float = bounded(0.0, -WEIGHT_BOUND, WEIGHT_BOUND)
    """Per second of sole possession (negative while the opponents hold the ball)."""
    checkpoints: float = bounded(0.0, -WEIGHT_BOUND, WEIGHT_BOUND)
    """Total of the ten checkpoint bands (each pays a tenth of it, once per episode)."""
    ball_approach: float = bounded(0.0, -WEIGHT_BOUND, WEIGHT_BOUND)
    """Per half pitch length the team's nearest robot gets closer to the ball."""

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                raise ValueError(f"reward weight {item.name} must be finite, got {value!r}")
        check_ranges(self)


TERM_WEIGHTS: dict[str, str] = {
    "scoring": "goal",
    "goals": "goal",
    "ball_progress": "ball_progress",
    "possession": "possession",
    "checkpoints": "checkpoints",
    "ball_approach": "ball_approach",
}
"""Names a term list (``reward="scoring,checkpoints"``) may use → the `RewardSpec` weight."""

DEFAULT_WEIGHTS = RewardSpec(goal=1.0, ball_progress=0.2, possession=0.02, checkpoints=1.0, ball_approach=1.0)
"""The weight a term gets when a term list names it."""

REWARDS: dict[str, RewardSpec] = {
    "sparse": RewardSpec(),
    "shaped": RewardSpec(goal=1.0, ball_progress=0.2, possession=0.02),
    "scoring": RewardSpec(),
    "checkpoints": RewardSpec(goal=1.0, checkpoints=1.0),
    "academy": RewardSpec(goal=1.0, checkpoints=1.0, ball_approach=1.0, possession=0.01),
}
"""Reward presets by name. ``sparse`` and ``scoring``: goals alone. ``shaped``: a run from the
centre spot to the goal line earns 0.2, ten seconds of possession 0.2, next to 1 for the goal.
``checkpoints``: Google Research Football's ``scoring,checkpoints`` (ten bands of 0.1 on the
way to goal). ``academy``: checkpoints, plus approaching the ball (a robot 3 m from the ball on
a 12 m pitch earns 0.5 getting to it) and a little possession (0.1 for ten seconds)."""


def parse_reward(text: str) -> RewardSpec:
    """A preset name (`REWARDS`) or a comma-separated list of terms (`TERM_WEIGHTS`), each at
    its `DEFAULT_WEIGHTS` weight, the others off; `ValueError` naming what is unknown."""
    if text in REWARDS:
        return REWARDS[text]
    names = [name.strip() for name in text.split(",")]
    unknown = [name for name in names if name not in TERM_WEIGHTS]
    if not text.strip() or unknown:
        raise ValueError(
            f"reward must be a preset ({', '.join(sorted(REWARDS))}) or a comma-separated list of terms "
            f"({', '.join(TERM_WEIGHTS)}), got {text!r}"
        )
    chosen = {TERM_WEIGHTS[name] for name in names}
    weights = {item.name: getattr(DEFAULT_WEIGHTS, item.name) if item.name in chosen else 0.0
               for item in fields(RewardSpec)}
    return RewardSpec(**weights)
