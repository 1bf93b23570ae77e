"""`evaluate`: a policy (or random actions) over seeded episodes of a scenario.

Episode ``i`` is ``reset(seed=seed + i)``, so the same seed gives every policy the same starts.
A policy samples its Gaussian (as trained; ``deterministic``: its mean,
`robosoccer.learn.policy.Policy`) for every learner of the scenario; ``"random"`` samples the
box uniformly; the draws come from one generator seeded from ``seed``. The result: the score
rate (fraction of episodes in which the learning team scored), the mean return of the learning
team, the mean episode length (steps and simulated seconds) and how the episodes ended.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robosoccer.env import parallel_env
from robosoccer.match_config import load_match

RANDOM = "random"
"""The policy argument meaning: uniform random box actions."""


@dataclass(frozen=True, slots=True)
class EvaluationResult:
    """What `evaluate` measured."""

    policy: str
    scenario: str
    deterministic: bool
    episodes: int
    seed: int
    score_rate: float
    mean_return: float
    mean_length: float
    """Steps (decisions) per episode."""
    mean_seconds: float
    """Simulated seconds per episode."""
    ends: dict[str, int] = field(default_factory=dict)
    """How many episodes ended each way (``infos["end"]``)."""

    def to_json(self) -> dict[str, Any]:
        table = asdict(self)
        for key in ("score_rate", "mean_return", "mean_length", "mean_seconds"):
            table[key] = round(table[key], 6)
        return table


def evaluate(
    policy: str, scenario: str, *, episodes: int = 30, seed: int = 0, deterministic: bool = False
) -> EvaluationResult:
    """Play ``episodes`` of ``scenario`` with ``policy`` (a policy.zip path or ``"random"``)."""
    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes!r}")
    config = load_match(scenario)
    env = parallel_env(match=config, action_format="box")
    if env.learners == "both":
        raise ValueError(f"{config.name}: evaluate needs one learning team (scenario learners 'cyan' or 'magenta')")
    agents = env.possible_agents
    team = env.agent_team(agents[0]).value
    act: Callable[[NDArray[np.float32]], NDArray[np.float32]]
    rng = np.random.default_rng(seed)
    if policy == RANDOM:

        def act(observations: NDArray[np.float32]) -> NDArray[np.float32]:
            return rng.uniform(-1.0, 1.0, size=(len(observations), 5)).astype(np.float32)
    else:
        from robosoccer.learn.policy import Policy  # noqa: PLC0415  torch only for a real policy

        loaded = Policy(policy)
        if loaded.size != env.observation_layout.size:
            raise ValueError(
                f"{policy}: trained on {loaded.size} observations ({loaded.meta.team_size} a side), "
                f"{config.name} gives {env.observation_layout.size}"
            )

        def act(observations: NDArray[np.float32]) -> NDArray[np.float32]:
            return loaded.act(observations, None if deterministic else rng)
    scored = 0
    returns: list[float] = []
    lengths: list[int] = []
    seconds: list[float] = []
    ends: Counter[str] = Counter()
    for i in range(episodes):
        observations, _ = env.reset(seed=seed + i)
        total, steps = 0.0, 0
        while env.agents:
            actions = act(np.stack([observations[a] for a in agents]))
            observations, rewards, _, _, infos = env.step(dict(zip(agents, actions, strict=True)))
            total += rewards[agents[0]]
            steps += 1
        last = infos[agents[0]]
        scored += last["score"][team] > 0
        returns.append(total)
        lengths.append(steps)
        seconds.append(last["t"])
        ends[str(last["end"])] += 1
    env.close()
    return EvaluationResult(
        policy=policy, scenario=scenario, deterministic=deterministic and policy != RANDOM, episodes=episodes,
        seed=seed, score_rate=scored / episodes,
        mean_return=float(np.mean(returns)), mean_length=float(np.mean(lengths)),
        mean_seconds=float(np.mean(seconds)), ends=dict(sorted(ends.items())),
    )
