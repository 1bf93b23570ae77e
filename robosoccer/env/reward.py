"""Rewards: per team, from the referee's events, the ball and the robots, shared by the team's agents.

Five terms, each a weight of `RewardSpec` (`robosoccer.reward_spec`) times a quantity. The
first three are zero-sum (what one team gains the other loses, so self-play stays zero-sum);
the last two are each team's own, as in Google Research Football:

``goals`` (weight ``goal``)
    +1 for every goal the team is credited with, −1 for every goal against (an own goal counts
    for the attackers, as the referee credits it).
``ball_progress``
    The ball's advance toward the opponents' goal during the step, in half pitch lengths
    (centre spot → goal line is 1). Counted only when the ball is live after the step, so the
    referee's placements after a stoppage earn nothing.
``possession``
    Seconds the team held the ball (a robot's IR sensors see it) during the step, +dt when
    only the team holds it, −dt when only the opponents do.
``checkpoints``
    Google Research Football's checkpoints: ten bands of the ball's distance d to the centre of
    the opponents' goal, in half pitch lengths, band k (0 … 9) reached at d ≤ 0.99 − 0.8·k/9
    (so from just inside the centre line down to 0.19, 1.1 m on the 12 m pitch). Each band pays
    weight/10 once per episode, the first time it is reached while the team alone controls the
    ball (one of its robots touches or holds it, no opponent does) and the ball is live; a goal
    for the team pays every band not yet paid. Not zero-sum.
``ball_approach``
    The decrease, during the step, of the distance from the team's nearest robot to the ball,
    in half pitch lengths (negative when it grows), while the ball is live after the step.
    Potential-based: over an episode it sums to the distance at the start minus the distance at
    the end, so it teaches going to the ball without changing which policy is best. Not zero-sum.

``reward="sparse"`` (the default outside scenarios) is goals alone; the other presets and term
lists are in `robosoccer.reward_spec`; an academy scenario's match file gives its own weights
(``[scenario.reward]``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from robosoccer.game import Event, EventKind, GameState, Team, attack_direction
from robosoccer.reward_spec import REWARDS, RewardSpec, parse_reward

TERMS = ("goals", "ball_progress", "possession", "checkpoints", "ball_approach")
"""Names of the terms in ``infos[agent]["reward_terms"]``, weights applied."""

CHECKPOINT_BANDS = 10
CHECKPOINT_FAR = 0.99
"""Distance of band 0 (the farthest) from the goal's centre, half pitch lengths."""
CHECKPOINT_SPAN = 0.8
"""From band 0 to band 9, half pitch lengths."""


def checkpoint_bands(distance: float) -> int:
    """How many checkpoint bands a ball ``distance`` (half pitch lengths) from the goal's centre
    has reached: 0 beyond `CHECKPOINT_FAR`, 10 at 0.19 and nearer."""
    if distance > CHECKPOINT_FAR:
        return 0
    step = CHECKPOINT_SPAN / (CHECKPOINT_BANDS - 1)
    return min(CHECKPOINT_BANDS, math.floor((CHECKPOINT_FAR - distance) / step + 1e-9) + 1)


@dataclass(frozen=True, slots=True)
class StepFacts:
    """What one decision period did, world frame: the inputs of every reward term."""

    events: list[Event]
    state: GameState
    """Game state after the step."""
    ball_dx: float
    """Ball x after minus before, m."""
    holders: frozenset[Team]
    """Teams with a robot whose IR sensors see the ball after the step."""
    dt: float
    """Length of the decision period, s."""
    ball: tuple[float, float] = (0.0, 0.0)
    """Ball position after the step, m."""
    controllers: frozenset[Team] = frozenset()
    """Teams with a robot touching or holding the ball after the step (the referee's contacts)."""
    nearest_before: dict[Team, float] = field(default_factory=dict)
    """Per team: distance from its nearest robot's centre to the ball before the step, m."""
    nearest_after: dict[Team, float] = field(default_factory=dict)
    """The same after the step, m."""


def team_terms(
    spec: RewardSpec, facts: StepFacts, team: Team, half_length: float, collected: int = 0
) -> tuple[tuple[float, float, float, float, float], int]:
    """The weighted terms of ``team`` for one step, in `TERMS` order, and how many checkpoint
    bands the team has been paid after it (``collected``: before it)."""
    live = facts.state.mode.is_live
    goals = 0.0
    scored = False
    if spec.goal or spec.checkpoints:
        for event in facts.events:
            if event.kind == EventKind.GOAL:
                scored = scored or event.team is team
                goals += spec.goal if event.team is team else -spec.goal
    direction = attack_direction(team, facts.state.half)
    progress = 0.0
    if spec.ball_progress and live:
        progress = spec.ball_progress * direction * facts.ball_dx / half_length
    possession = 0.0
    if spec.possession and len(facts.holders) == 1:
        possession = spec.possession * facts.dt * (1.0 if team in facts.holders else -1.0)
    checkpoints = 0.0
    if spec.checkpoints:
        reached = collected
        if scored:
            reached = CHECKPOINT_BANDS
        elif live and facts.controllers == {team}:
            bx, by = facts.ball
            distance = math.hypot(bx - direction * half_length, by) / half_length
            reached = max(collected, checkpoint_bands(distance))
        checkpoints = spec.checkpoints * (reached - collected) / CHECKPOINT_BANDS
        collected = reached
    approach = 0.0
    if spec.ball_approach and live and team in facts.nearest_before and team in facts.nearest_after:
        approach = spec.ball_approach * (facts.nearest_before[team] - facts.nearest_after[team]) / half_length
    return (goals, progress, possession, checkpoints, approach), collected


class Rewarder:
    """The terms of every team, step by step, with the one piece of memory they need: the
    checkpoint bands each team has been paid this episode (`reset` at each episode)."""

    def __init__(self, spec: RewardSpec, half_length: float) -> None:
        self.spec = spec
        self.half_length = half_length
        self.collected: dict[Team, int] = dict.fromkeys(Team, 0)

    def reset(self) -> None:
        self.collected = dict.fromkeys(Team, 0)

    def terms(self, facts: StepFacts, team: Team) -> tuple[float, float, float, float, float]:
        """``team``'s weighted terms for the step ``facts`` describes (`TERMS` order)."""
        values, self.collected[team] = team_terms(self.spec, facts, team, self.half_length, self.collected[team])
        return values


def reward_spec(reward: str | RewardSpec) -> RewardSpec:
    """The ``reward`` argument as a `RewardSpec`: a preset, a term list or a spec as is."""
    if isinstance(reward, RewardSpec):
        return reward
    if isinstance(reward, str):
        return parse_reward(reward)
    raise TypeError(f"reward must be a preset name, a term list or a RewardSpec, got {reward!r}")


__all__ = ["REWARDS", "TERMS", "RewardSpec", "Rewarder", "StepFacts", "checkpoint_bands", "reward_spec",
           "team_terms"]
