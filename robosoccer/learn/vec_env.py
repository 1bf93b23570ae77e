"""`MatchesVecEnv`: copies of a `SoccerEnv` as one Stable-Baselines3 `VecEnv`, in this process.

Entry ``j·k + i`` is learning agent ``i`` of copy ``j`` (``k`` agents a copy): parameter
sharing, one policy for every learner, each with its own observation (its team's frame). A
single-learner scenario is the special case ``k = 1`` — a plain single-agent env. Every copy
runs in this process: no worker processes or threads, so nothing is left to hang at exit.

When a copy's episode ends its entries are ``done``, their infos carry SB3's
``terminal_observation`` and ``TimeLimit.truncated`` (a time limit is a truncation: the value
is bootstrapped), the first entry's info an ``episode`` record (``r`` the team's return, ``l``
its length in steps; SB3's ``ep_rew_mean``), and the copy starts its next episode at once. Seeds:
copy j's first reset is seeded from ``SeedSequence(seed)``, later ones draw from the copy's own
generator (`SoccerEnv.reset`).

`episodes` collects every finished episode (`Episode`) for the score rate; ``observed_low`` /
``observed_high`` are the range each observation field took, which `robosoccer.learn.policy_file`
keeps with the policy.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from stable_baselines3.common.vec_env import VecEnv

from robosoccer.env import SoccerEnv


@dataclass(frozen=True, slots=True)
class Episode:
    """One finished episode of one copy: the learning team's view."""

    ret: float
    """Return of the learning team (each learner gets the team's reward), dimensionless."""
    length: int
    """Steps (decisions)."""
    scored: bool
    """The learning team scored at least once."""
    end: str | None
    """Why it ended (``infos["end"]``)."""


class MatchesVecEnv(VecEnv):
    """``n_copies`` copies of ``make()`` (a one-team-learning `SoccerEnv` in the box format)."""

    def __init__(self, make: Callable[[], SoccerEnv], n_copies: int, seed: int) -> None:
        self.envs = [make() for _ in range(n_copies)]
        first = self.envs[0]
        if first.action_format != "box":
            raise ValueError("MatchesVecEnv needs action_format='box'")
        if len({first.agent_team(a) for a in first.possible_agents}) != 1:
            raise ValueError("MatchesVecEnv trains one team: give learners='cyan' or 'magenta'")
        self.agents = list(first.possible_agents)
        self.k = len(self.agents)
        self.team = first.agent_team(self.agents[0]).value
        observation_space = first.observation_space(self.agents[0])
        super().__init__(n_copies * self.k, observation_space, first.action_space(self.agents[0]))
        self._seeds = [int(s) for s in np.random.SeedSequence(seed).generate_state(n_copies)]
        self._obs = np.zeros((self.num_envs, observation_space.shape[0]), dtype=np.float32)
        self._actions: NDArray[np.float32] = np.zeros((self.num_envs, 5), dtype=np.float32)
        self._returns = [0.0] * n_copies
        self._lengths = [0] * n_copies
        self.episodes: list[Episode] = []
        self.observed_low = np.full(observation_space.shape, np.inf, dtype=np.float32)
        self.observed_high = np.full(observation_space.shape, -np.inf, dtype=np.float32)

    def _put(self, j: int, observations: dict[str, NDArray[np.float32]]) -> None:
        k = self.k
        for i, agent in enumerate(self.agents):
            self._obs[j * k + i] = observations[agent]

    def reset(self) -> NDArray[np.float32]:
        for j, env in enumerate(self.envs):
            observations, _ = env.reset(seed=self._seeds[j])
            self._put(j, observations)
            self._returns[j], self._lengths[j] = 0.0, 0
        self._observe()
        return self._obs.copy()

    def _observe(self) -> None:
        np.minimum(self.observed_low, self._obs.min(axis=0), out=self.observed_low)
        np.maximum(self.observed_high, self._obs.max(axis=0), out=self.observed_high)

    def step_async(self, actions: NDArray[np.float32]) -> None:
        self._actions = actions

    def step_wait(self) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.bool_], list[dict[str, Any]]]:
        k = self.k
        rewards = np.zeros(self.num_envs, dtype=np.float32)
        dones = np.zeros(self.num_envs, dtype=bool)
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        actions = self._actions
        for j, env in enumerate(self.envs):
            observations, reward, terminations, truncations, info = env.step(
                {agent: actions[j * k + i] for i, agent in enumerate(self.agents)}
            )
            lead = self.agents[0]
            self._returns[j] += reward[lead]
            self._lengths[j] += 1
            for i, agent in enumerate(self.agents):
                rewards[j * k + i] = reward[agent]
            if env.agents:
                self._put(j, observations)
                continue
            last = info[lead]
            truncated = truncations[lead] and not terminations[lead]
            for i, agent in enumerate(self.agents):
                dones[j * k + i] = True
                infos[j * k + i] = {"terminal_observation": observations[agent], "TimeLimit.truncated": truncated}
            infos[j * k]["episode"] = {"r": self._returns[j], "l": self._lengths[j]}
            self.episodes.append(Episode(self._returns[j], self._lengths[j], last["score"][self.team] > 0, last["end"]))
            self._returns[j], self._lengths[j] = 0.0, 0
            fresh, _ = env.reset()
            self._put(j, fresh)
        self._observe()
        return self._obs.copy(), rewards, dones, infos

    def close(self) -> None:
        for env in self.envs:
            env.close()

    # -- the rest of SB3's VecEnv interface: attributes of the copies, per entry ----------

    def _copies(self, indices: int | Iterable[int] | None) -> list[SoccerEnv]:
        if indices is None:
            entries: Iterable[int] = range(self.num_envs)
        elif isinstance(indices, int):
            entries = [indices]
        else:
            entries = indices
        return [self.envs[i // self.k] for i in entries]

    def get_attr(self, attr_name: str, indices: int | Iterable[int] | None = None) -> list[Any]:
        return [getattr(env, attr_name) for env in self._copies(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: int | Iterable[int] | None = None) -> None:
        for env in self._copies(indices):
            setattr(env, attr_name, value)

    def env_method(self, method_name: str, *method_args: Any, indices: int | Iterable[int] | None = None,
                   **method_kwargs: Any) -> list[Any]:
        return [getattr(env, method_name)(*method_args, **method_kwargs) for env in self._copies(indices)]

    def env_is_wrapped(self, wrapper_class: type, indices: int | Iterable[int] | None = None) -> list[bool]:
        return [False for _ in self._copies(indices)]
