"""`train`: PPO (Stable-Baselines3) on a scenario, for a wall-clock or a step budget.

The learners of the scenario (its ``learners``, one team) share one policy (`MatchesVecEnv`,
`COPIES` matches in this process); the other team plays the match file's strategy. PPO's
settings are `PPO_SETTINGS` (the rollout shrinks for a budget smaller than one rollout). Written
to ``out``:

``policy.zip``              the final actor (`robosoccer.learn.policy_file`): ``policy:out/policy.zip``
``model.zip``               SB3's whole model (actor, critic, optimiser), to continue training
``checkpoints/policy-<steps>.zip``  the actor every ``checkpoint_minutes`` of wall time
``progress.csv``            SB3's log, one row per rollout (``rollout/ep_rew_mean``,
                            ``rollout/score_rate``, ``train/*``, ``time/fps``); also TensorBoard
                            event files in ``tb/`` when the tensorboard package is installed
``episodes.csv``            every finished episode: ``steps`` (training steps so far), ``return``,
                            ``length``, ``scored`` (0/1), ``end``
``run.json``                the run: scenario, seed, budget, settings, versions, the result

`progress` is called after every rollout with a `TrainProgress`. Ctrl-C stops training after
the step in progress: the policy so far is written as at the end and `TrainResult.interrupted`
says so.
"""

from __future__ import annotations

import csv
import json
import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import stable_baselines3
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import configure

from robosoccer.env import SoccerEnv, parallel_env
from robosoccer.learn.policy_file import PolicyMeta, save_policy
from robosoccer.learn.vec_env import Episode, MatchesVecEnv
from robosoccer.match_config import MatchConfig, load_match

COPIES = 8
"""Matches stepped side by side (in this process): the rollout's width."""
ROLLOUT = 256
"""Steps per copy and rollout: 2,048 steps per PPO update with `COPIES` copies."""
PPO_SETTINGS: dict[str, Any] = {
    "batch_size": 256,
    "n_epochs": 10,
    "learning_rate": 1e-3,
    "gamma": 0.995,
    "gae_lambda": 0.95,
    "clip_range": 0.2,
    "ent_coef": 0.0,
}
"""PPO's settings besides the rollout: SB3's defaults, but batch 256 for a 2,048-step rollout,
a discount for 25 decisions a second (a horizon of 1 / (1 − γ) = 200 decisions, 8 s) and a
learning rate of 1e-3 (8 minutes on academy/empty_goal, seed 0, 30 evaluation episodes: score
rate 0.33, against 0.20 at SB3's 3e-4)."""
START_ACTION = (-0.4, 0.0, 0.0, 0.5, -1.0)
"""The box action the actor starts from (its output layer's bias; SB3 draws the weights near 0):
state 1, straight ahead, half speed, handler on, no kick (a kick, ``a[4] > 0``, one step in 50
under the starting noise). PPO's own start, every number 0, is state 2 — rotating on the spot —
with a kick half the time: it explores by spinning, and every kick near the ball takes the
simulation's slower period-by-period path. Measured on academy/empty_goal, 8 minutes each: a
start at −1 reached a score rate of 0.28 (sampled), at −0.6 or −0.2 0.06. The kick is a hinge
(nothing for ``a[4] ≤ 0``), so such a policy's mean may never kick: it scores when sampled."""
LOG_STD_INIT = -0.5
"""The Gaussian's starting log standard deviation (std 0.61 in box units; SB3's default is 0)."""
HIDDEN = (64, 64)
ACTIVATION = "tanh"
"""The actor's and critic's layers (SB3's default MlpPolicy)."""
ALGOS = ("ppo",)
WINDOW = 100
"""Episodes over which the progress's return and score rate are averaged."""


@dataclass(frozen=True, slots=True)
class TrainProgress:
    """Where a training run is, after a rollout."""

    steps: int
    """Environment steps so far (every learner's step counts)."""
    elapsed: float
    """Wall seconds since training started."""
    episodes: int
    mean_return: float | None
    """The learning team's mean return over the last `WINDOW` episodes (None before one ended)."""
    score_rate: float | None
    """Fraction of the last `WINDOW` episodes in which the learning team scored."""


@dataclass(frozen=True, slots=True)
class TrainResult:
    """A finished (or interrupted) run."""

    scenario: str
    out: str
    policy: str
    steps: int
    seconds: float
    episodes: int
    mean_return: float | None
    score_rate: float | None
    checkpoints: tuple[str, ...] = ()
    interrupted: bool = False
    settings: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        table = asdict(self)
        table["seconds"] = round(self.seconds, 2)
        table["checkpoints"] = list(self.checkpoints)
        return table


def window(episodes: list[Episode]) -> tuple[float | None, float | None]:
    """(mean return, score rate) over the last `WINDOW` episodes; (None, None) before any."""
    last = episodes[-WINDOW:]
    if not last:
        return None, None
    return sum(e.ret for e in last) / len(last), sum(e.scored for e in last) / len(last)


def scenario_env(config: MatchConfig) -> SoccerEnv:
    """The env a scenario trains in: its learners (one team) in the box format."""
    env = parallel_env(match=config, action_format="box")
    if env.learners == "both":
        raise ValueError(f"{config.name}: train needs one learning team (scenario learners 'cyan' or 'magenta')")
    return env


class _Watch(BaseCallback):
    """Stops at the wall-clock budget, logs the score rate, writes episodes and checkpoints."""

    def __init__(self, run: _Run) -> None:
        super().__init__()
        self.run = run

    def _on_step(self) -> bool:
        return self.run.on_step(self.num_timesteps)

    def _on_rollout_end(self) -> None:
        self.run.on_rollout(self.num_timesteps, self.logger)


class _Run:
    """The mutable bookkeeping of one training run (what `_Watch` calls back into)."""

    def __init__(self, vec: MatchesVecEnv, out: Path, deadline: float | None, checkpoint_every: float, *,
                 save: Callable[[Path, int], None], progress: Callable[[TrainProgress], None] | None) -> None:
        self.vec, self.out, self.deadline = vec, out, deadline
        self.checkpoint_every, self.save, self.progress = checkpoint_every, save, progress
        self.started = time.perf_counter()
        self.next_checkpoint = self.started + checkpoint_every
        self.checkpoints: list[str] = []
        self.written = 0
        self.file = (out / "episodes.csv").open("w", newline="", encoding="utf-8")
        self.rows = csv.writer(self.file)
        self.rows.writerow(["steps", "return", "length", "scored", "end"])

    def on_step(self, steps: int) -> bool:
        now = time.perf_counter()
        if now >= self.next_checkpoint:
            path = self.out / "checkpoints" / f"policy-{steps}.zip"
            self.save(path, steps)
            self.checkpoints.append(str(path))
            self.next_checkpoint = now + self.checkpoint_every
        return self.deadline is None or now < self.deadline

    def on_rollout(self, steps: int, logger: Any) -> None:
        episodes = self.vec.episodes
        for episode in episodes[self.written:]:
            self.rows.writerow([steps, f"{episode.ret:.6g}", episode.length, int(episode.scored), episode.end])
        self.written = len(episodes)
        self.file.flush()
        mean_return, score_rate = window(episodes)
        if score_rate is not None:
            logger.record("rollout/score_rate", score_rate)
        if self.progress is not None:
            self.progress(TrainProgress(steps, time.perf_counter() - self.started, len(episodes), mean_return,
                                        score_rate))

    def close(self) -> None:
        self.file.close()


def train(
    scenario: str,
    *,
    algo: str = "ppo",
    minutes: float | None = None,
    steps: int | None = None,
    out: Path,
    seed: int = 0,
    checkpoint_minutes: float = 1.0,
    progress: Callable[[TrainProgress], None] | None = None,
) -> TrainResult:
    """Train on ``scenario`` (a match file or bundled name, e.g. "academy/empty_goal") for
    ``minutes`` of wall time or ``steps`` environment steps (exactly one; see the module
    docstring for what is written to ``out``). `ValueError` for a bad budget or algorithm,
    `robosoccer.config.ConfigError` for a bad scenario file."""
    if algo not in ALGOS:
        raise ValueError(f"algo must be one of {', '.join(ALGOS)}, got {algo!r}")
    if (minutes is None) == (steps is None):
        raise ValueError("give exactly one budget: minutes or steps")
    if minutes is not None and not (math.isfinite(minutes) and minutes > 0):
        raise ValueError(f"minutes must be > 0, got {minutes!r}")
    if steps is not None and steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps!r}")
    config = load_match(scenario)
    scenario_env(config)  # a scenario without one learning team fails here, before any file
    torch.set_num_threads(1)  # the matches are the work; a 64-wide MLP needs no second thread
    out.mkdir(parents=True, exist_ok=True)
    (out / "checkpoints").mkdir(exist_ok=True)

    vec = MatchesVecEnv(lambda: scenario_env(config), COPIES, seed)
    rollout = ROLLOUT if steps is None else max(8, min(ROLLOUT, steps // vec.num_envs))
    settings = {**PPO_SETTINGS, "n_steps": rollout, "batch_size": min(PPO_SETTINGS["batch_size"],
                                                                     rollout * vec.num_envs)}
    model = PPO("MlpPolicy", vec, seed=seed, device="cpu", verbose=0,
                policy_kwargs={"net_arch": list(HIDDEN), "log_std_init": LOG_STD_INIT}, **settings)
    output = model.policy.action_net
    assert isinstance(output, torch.nn.Linear)
    with torch.no_grad():
        output.bias.copy_(torch.tensor(START_ACTION))
    formats = ["csv"]
    try:
        import tensorboard  # noqa: F401, PLC0415  # optional: TensorBoard event files when it is there
        formats.append("tensorboard")
    except ImportError:
        pass
    model.set_logger(configure(str(out), formats))
    layout = vec.envs[0].observation_layout

    def save(path: Path, done: int) -> None:
        policy = model.policy
        actor = torch.nn.Sequential(*policy.mlp_extractor.policy_net, policy.action_net)
        low, high = vec.observed_low, vec.observed_high
        seen = bool(math.isfinite(float(low.min())))
        meta = PolicyMeta(
            scenario=scenario,
            team_size=config.players,
            pitch_length=config.pitch_spec().length,
            half_duration=config.rules.half_duration,
            decision_hz=config.rates.decision_hz,
            observation_fields=tuple(f.name for f in layout.fields),
            hidden=HIDDEN,
            activation=ACTIVATION,
            log_std=tuple(float(v) for v in policy.log_std.detach().numpy()),
            observed_low=tuple(float(v) for v in (low if seen else layout.low)),
            observed_high=tuple(float(v) for v in (high if seen else layout.high)),
            steps=done,
        )
        save_policy(path, actor, meta)

    deadline = None if minutes is None else time.perf_counter() + 60.0 * minutes
    run = _Run(vec, out, deadline, 60.0 * checkpoint_minutes, save=save, progress=progress)
    interrupted = False
    try:
        model.learn(total_timesteps=steps if steps is not None else 10**12, callback=_Watch(run))
    except KeyboardInterrupt:
        interrupted = True
    finally:
        run.close()
        vec.close()
    seconds = time.perf_counter() - run.started
    save(out / "policy.zip", model.num_timesteps)
    model.save(out / "model.zip")
    mean_return, score_rate = window(vec.episodes)
    result = TrainResult(
        scenario=scenario, out=str(out), policy=str(out / "policy.zip"), steps=int(model.num_timesteps),
        seconds=seconds, episodes=len(vec.episodes), mean_return=mean_return, score_rate=score_rate,
        checkpoints=tuple(run.checkpoints), interrupted=interrupted,
        settings={"algo": algo, "copies": COPIES, "hidden": list(HIDDEN), "activation": ACTIVATION,
                  "start_action": list(START_ACTION), "log_std_init": LOG_STD_INIT, **settings},
    )
    versions = {"torch": torch.__version__, "stable_baselines3": stable_baselines3.__version__}
    run_file = {"scenario": scenario, "seed": seed, "minutes": minutes, "steps": steps, "versions": versions,
                "result": result.to_json()}
    (out / "run.json").write_text(json.dumps(run_file, indent=1), encoding="utf-8")
    return result
