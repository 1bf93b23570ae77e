"""`SoccerEnv`: a `Match` as a PettingZoo `ParallelEnv` — translation and delegation only.

Each `step` is one decision period of the match (1 / ``rates.decision_hz``): every learning
agent's action becomes a `Command` (`robosoccer.env.action`; no action: None), the other team's
robots, if any, ask their strategy through the runner (`robosoccer.runner.Runner`, as every
match does), the match advances (`Match.apply`: a robot without a valid command keeps its last
one until the watchdog, `MotionSpec.watchdog`, then state 0), and every robot's
`Sense` (`Match.observe`) becomes its observation (`robosoccer.env.observation`). Rewards come
from the referee's events and the ball (`robosoccer.env.reward`). The game itself — physics,
referee, placements, perception — is the match's; nothing here decides anything about soccer.

Scenes: ``initializer`` (a `robosoccer.scene.Initializer`, default the kick-off) places ball
and robots at every reset; ``reset(options={"scene": scene})`` starts one episode from a given
`robosoccer.scene.Scene` instead.

Scenarios (a match file with ``[scenario]``, `robosoccer.scenario`: the academy in
``matches/academy/``): the match starts from the scenario's seeded draw; the episode ends early
— terminated — at the first step with an event the scenario's ``end_on`` lists (a goal, the
ball out, any stoppage), and is truncated at its ``time_limit``; its ``learners`` and
``[scenario.reward]`` are the defaults of those arguments; its parked robots get state 0.

Episodes: all agents terminate together at full time (or a scenario's end); all are truncated
together after ``max_cycles`` steps (None: never) or at a scenario's time limit. Seeding:
``reset(seed=s)`` plays `Match(config, s)`;
``reset()`` draws the match seed from the env's own generator (seeded by the last seeded reset,
else once from OS entropy), never from numpy's global state.
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle
from numpy.typing import NDArray
from pettingzoo import ParallelEnv

from robosoccer.command import STOP, Command
from robosoccer.config import override
from robosoccer.env.action import ACTION_FORMATS
from robosoccer.env.observation import ObservationLayout
from robosoccer.env.reward import TERMS, Rewarder, RewardSpec, StepFacts, reward_spec
from robosoccer.env.state import STATE_FRAMES, StateLayout, TeamStateLayout
from robosoccer.fault import Fault
from robosoccer.game import Event, PlayMode, Team
from robosoccer.match import Match
from robosoccer.match_config import MatchConfig, load_match
from robosoccer.runner import Runner
from robosoccer.scenario import STOPPED_END
from robosoccer.scene import FixedScene, Initializer, Scene
from robosoccer.sense import Sense

LEARNERS: dict[str, tuple[Team, ...]] = {
    "cyan": (Team.CYAN,),
    "magenta": (Team.MAGENTA,),
    "both": (Team.CYAN, Team.MAGENTA),
}
"""The ``learners`` argument: which teams the agents are."""

DEFAULT_MATCH = "3v3"

metadata: dict[str, Any] = {
    "name": "robosoccer_v0",
    "render_modes": ["human", "rgb_array"],
    "render_fps": 50,
    "is_parallelizable": True,
}
"""Class-level metadata; each env's ``metadata`` sets ``render_fps`` to its match's decision rate."""


def resolve_match(match: str | os.PathLike[str] | MatchConfig, perception: str | None) -> MatchConfig:
    """The match config an env plays: a file path or bundled name, or a config as is."""
    if isinstance(match, MatchConfig):
        config = match
    elif isinstance(match, str | os.PathLike):
        config = load_match(os.fspath(match))
    else:
        raise TypeError(f"match must be a match file path, a bundled match name or a MatchConfig, got {match!r}")
    if perception is not None:
        config = override(config, {"perception": perception}, source="the perception argument")
    return config


class SoccerEnv(ParallelEnv[str, NDArray[np.float32], Any], EzPickle):  # type: ignore[misc]  # untyped bases
    """Robot soccer for multi-agent RL; see docs/env.md for every argument, field and term.

    Arguments (keyword only; anything else raises TypeError):

    - ``match``: match file path, bundled name ("1v1", "3v3", …) or a `MatchConfig`.
    - ``learners``: "both", "cyan" or "magenta" (default: a scenario's ``learners``, else "both").
    - ``opponent``: strategy spec of the other team when ``learners`` is one team (default: the
      match file's strategy for that team); an error with ``learners="both"``.
    - ``max_cycles``: steps before truncation (None: play to full time).
    - ``render_mode``: None, "rgb_array" or "human".
    - ``action_format``: "dict" (the robot's parameters) or "box" (flat [−1, 1]⁵).
    - ``reward``: a preset ("sparse", "shaped", "scoring", "checkpoints", "academy"), a
      comma-separated term list ("scoring,checkpoints,ball_approach") or a `RewardSpec`
      (default: a scenario's ``[scenario.reward]``, else "sparse").
    - ``perception``: "ideal" or "realistic" (default: the match file's).
    - ``initializer``: a `robosoccer.scene.Initializer` placing ball and robots at every reset
      (default: the match file's scenario, else the kick-off); ``reset(options={"scene": scene})``
      overrides it for one episode.
    - ``state_frame``: the frame of `state`: "world" (default) or a team's, "cyan" or
      "magenta" (that team attacks +x, its robots first; `TeamStateLayout`).

    Pickling (`EzPickle`, for subprocess vector envs) rebuilds the env from these arguments: a
    fresh env that needs a reset, not a snapshot of the match.
    """

    metadata = metadata

    def __init__(
        self,
        *,
        match: str | os.PathLike[str] | MatchConfig = DEFAULT_MATCH,
        learners: str | None = None,
        opponent: str | None = None,
        max_cycles: int | None = None,
        render_mode: str | None = None,
        action_format: str = "dict",
        reward: str | RewardSpec | None = None,
        perception: str | None = None,
        initializer: Initializer | None = None,
        state_frame: str = "world",
    ) -> None:
        EzPickle.__init__(
            self, match=match, learners=learners, opponent=opponent, max_cycles=max_cycles, render_mode=render_mode,
            action_format=action_format, reward=reward, perception=perception, initializer=initializer,
            state_frame=state_frame,
        )
        self.config = resolve_match(match, perception)
        scenario = self.config.scenario
        if learners is None:
            learners = scenario.learners if scenario.enabled else "both"
        if reward is None:
            reward = scenario.reward if scenario.enabled else "sparse"
        if learners not in LEARNERS:
            raise ValueError(f"learners must be one of {sorted(LEARNERS)}, got {learners!r}")
        if opponent is not None and learners == "both":
            raise ValueError("opponent needs learners='cyan' or 'magenta' (with 'both' every robot is an agent)")
        counted = isinstance(max_cycles, int) and not isinstance(max_cycles, bool)
        if max_cycles is not None and (not counted or max_cycles < 1):
            raise ValueError(f"max_cycles must be a positive integer or None, got {max_cycles!r}")
        if render_mode is not None and render_mode not in metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {metadata['render_modes']}, got {render_mode!r}")
        if action_format not in ACTION_FORMATS:
            raise ValueError(f"action_format must be one of {sorted(ACTION_FORMATS)}, got {action_format!r}")
        if state_frame not in STATE_FRAMES:
            raise ValueError(f"state_frame must be one of {', '.join(STATE_FRAMES)}, got {state_frame!r}")
        reward = reward_spec(reward)
        self.learners = learners
        self.max_cycles = max_cycles
        self.render_mode = render_mode
        self.action_format = action_format
        self.reward_spec = reward
        self.initializer = initializer
        self.scenario = scenario if scenario.enabled else None
        """The match file's scenario (`robosoccer.scenario.ScenarioSpec`), or None."""
        self._end_on = frozenset(scenario.end_on) if scenario.enabled else frozenset()
        self._end_on_stop = STOPPED_END in self._end_on
        self._time_limit = scenario.time_limit if scenario.enabled and scenario.time_limit > 0 else None
        self.metadata = {**metadata, "render_fps": self.config.rates.decision_hz}

        self.match = Match(self.config, 0)  # replaced at every reset; fixes the robots' order
        robots = self.match.robots
        teams = LEARNERS[learners]
        self._rows = [i for i, r in enumerate(robots) if r.team in teams]
        """Robot index of each agent, in agent order."""
        self.possible_agents: list[str] = [robots[i].key() for i in self._rows]
        self._agent_rows = list(zip(self.possible_agents, self._rows, strict=True))
        """(agent, robot index) pairs, in agent order."""
        self.agents: list[str] = []
        self._agent_team = {robots[i].key(): robots[i].team for i in self._rows}
        self._robot_teams = [r.team for r in robots]
        """Team of each robot, in robot order."""
        self._teams = teams

        parked = scenario.parked() if scenario.enabled else frozenset()
        self._parked = [i for i, r in enumerate(robots) if (r.team, r.number) in parked]
        """Robot index of each parked robot (a scenario's: state 0 throughout)."""
        other = [t for t in Team if t not in teams]
        spec = opponent or (getattr(self.config, other[0].value) if other else None)
        self._others = [i for i, r in enumerate(robots) if r.team not in teams and spec and i not in self._parked]
        """Robot index of each robot a strategy drives (the other team's, with an opponent)."""
        self._runner = Runner.of([spec] * len(self._others)) if spec and self._others else None
        self.opponent = spec

        pitch = self.config.pitch_spec()
        self.observation_layout = ObservationLayout(self.config.players, pitch.length, self.config.rules.half_duration)
        self.state_frame = state_frame
        if state_frame == "world":
            self.state_layout: StateLayout | TeamStateLayout = StateLayout(
                [r.key() for r in robots], pitch.length, self.config.rules.half_duration)
        else:
            self.state_layout = TeamStateLayout(Team(state_frame), self.config.players, pitch.length,
                                                self.config.rules.half_duration)
        self._format = ACTION_FORMATS[action_format]()
        agents = self.possible_agents
        self.observation_spaces: dict[str, spaces.Box] = {a: self.observation_layout.space() for a in agents}
        self.action_spaces: dict[str, spaces.Space[Any]] = {a: self._format.space() for a in self.possible_agents}
        self.state_space = self.state_layout.space()

        self._seeds: np.random.Generator | None = None
        self._senses: list[Sense] = []
        self._logged = 0
        self._cycles = 0
        self._ball_x = 0.0
        self._half_length = pitch.length / 2
        self._dt = 1.0 / self.config.rates.decision_hz
        self._clipped: dict[str, int] = {}
        self._rewarder = Rewarder(reward, self._half_length)
        self._returns: dict[Team, float] = dict.fromkeys(Team, 0.0)
        self._nearest: dict[Team, float] = {}
        self._end: str | None = None
        self._renderer: Any = None
        self._window: Any = None
        self._headless = False

    # -- spaces ---------------------------------------------------------------------------

    def observation_space(self, agent: str) -> spaces.Box:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space[Any]:
        return self.action_spaces[agent]

    def agent_team(self, agent: str) -> Team:
        """The team of ``agent`` (KeyError for an unknown agent)."""
        return self._agent_team[agent]

    # -- episode --------------------------------------------------------------------------

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, NDArray[np.float32]], dict[str, dict[str, Any]]]:
        """Start a new match: from the env's ``initializer`` (default: the kick-off), or from
        ``options["scene"]`` (a `robosoccer.scene.Scene`) if given; other options are accepted
        for the API and unused (PettingZoo's test suites pass their own)."""
        scene = (options or {}).get("scene")
        if scene is not None and not isinstance(scene, Scene):
            raise TypeError(f"options['scene'] must be a robosoccer.scene.Scene, got {type(scene).__name__}")
        initializer = FixedScene(scene) if scene is not None else self.initializer
        match = self.match = Match(self.config, self._match_seed(seed), initializer)
        if self._runner is not None:
            others = self._others
            rngs = [match.strategy_rng(i) for i in range(len(match.robots))]  # in order, as `run_match` draws them
            self._runner.reset([match.info(match.robots[i]) for i in others], [rngs[i] for i in others])
        self.agents = self.possible_agents[:]
        self._cycles = 0
        self._logged = 0
        self._clipped = dict.fromkeys(self.agents, 0)
        self._senses = match.observe()
        self._ball_x = float(match.sim.ball_position[0, 0])
        self._rewarder.reset()
        self._returns = dict.fromkeys(Team, 0.0)
        self._nearest = self._nearest_distances()
        self._end = None
        zero = dict.fromkeys(TERMS, 0.0)
        infos = self._infos([], dict.fromkeys(self.agents, False), {t: zero for t in self._teams})
        if self.render_mode == "human":
            self._show()
        return self._observations(), infos

    def step(self, actions: Mapping[str, Any]) -> tuple[
        dict[str, NDArray[np.float32]], dict[str, float], dict[str, bool], dict[str, bool], dict[str, dict[str, Any]]
    ]:
        """One decision period. A live agent without an action (or with None) sends no command:
        its robot keeps its last one until the watchdog (`MotionSpec.watchdog`, 0.1 s), then
        stops (state 0), as a real robot whose main controller went quiet."""
        if not self.agents:
            raise RuntimeError("the episode is over: call reset()")
        for agent in actions:
            if agent not in self._agent_team:
                raise KeyError(f"no agent {agent!r} (agents: {', '.join(self.possible_agents)})")
        match = self.match
        commands: list[Command | Fault | None] = [None] * len(match.robots)
        clipped_now: dict[str, bool] = {}
        decode, clipped_count = self._format.decode, self._clipped
        for agent, i in self._agent_rows:
            action = actions.get(agent)
            if action is None:
                clipped_now[agent] = False
                continue
            commands[i], clipped = decode(action)
            clipped_now[agent] = clipped
            clipped_count[agent] += clipped
        if self._runner is not None:
            senses = self._senses
            answers = self._runner.decide([senses[i] for i in self._others])
            for i, answer in zip(self._others, answers, strict=True):
                commands[i] = answer
        for i in self._parked:
            commands[i] = STOP
        live_before = match.state.mode.is_live
        match.apply(commands)
        events = match.events[self._logged:]
        self._logged = len(match.events)
        self._senses = match.observe()
        self._cycles += 1

        ball_x, ball_y = match.sim.ball_position[0].tolist()
        holding = match.sim.ir.tolist()  # per robot: its IR sensors see the ball
        holders = frozenset(team for team, holds in zip(self._robot_teams, holding, strict=True) if holds)
        controllers = frozenset(team for team, _ in match.snapshot.touching)
        nearest = self._nearest_distances()
        facts = StepFacts(events, match.state, ball_x - self._ball_x, holders, self._dt, (ball_x, ball_y),
                          controllers, self._nearest, nearest)
        self._ball_x = ball_x
        self._nearest = nearest
        terms = {}
        team_reward = {}
        for team in Team:  # both teams, learning or not: the returns of both are in the infos
            values = self._rewarder.terms(facts, team)
            terms[team] = dict(zip(TERMS, values, strict=True))
            team_reward[team] = float(sum(values))  # the sum of the terms, in TERMS order
            self._returns[team] += team_reward[team]
        agent_team = self._agent_team
        rewards = {a: team_reward[agent_team[a]] for a in self.agents}

        end = self._ending(events, live_before)
        terminated = match.done or end is not None
        if match.done and end is None:
            end = "full_time"
        truncated = False
        if not terminated:
            if self._time_limit is not None and match.time >= self._time_limit - 1e-9:
                truncated, end = True, "time_limit"
            elif self.max_cycles is not None and self._cycles >= self.max_cycles:
                truncated, end = True, "max_cycles"
        self._end = end
        terminations = dict.fromkeys(self.agents, terminated)
        truncations = dict.fromkeys(self.agents, truncated)
        observations = self._observations()
        infos = self._infos(events, clipped_now, terms)
        if terminated or truncated:
            self.agents = []
        if self.render_mode == "human":
            self._show()
        return observations, rewards, terminations, truncations, infos

    def state(self) -> NDArray[np.float32]:
        """The global state (ground truth) for centralised critics, in ``state_frame``: the world
        frame (`StateLayout`) or a team's (`TeamStateLayout`)."""
        return self.state_layout.encode(self.match)

    def _ending(self, events: list[Event], live_before: bool) -> str | None:
        """Why a scenario's episode ends at this step (the first event kind of ``end_on`` seen,
        or "stopped" when play was stopped and ``end_on`` has it), else None."""
        if not self._end_on:
            return None
        for event in events:
            if event.kind in self._end_on:
                return str(event.kind)
        if self._end_on_stop and live_before and self.match.state.mode is PlayMode.STOPPED:
            return STOPPED_END
        return None

    def _nearest_distances(self) -> dict[Team, float]:
        """Per team: the distance from its nearest robot's centre to the ball now, m (only when
        a reward term needs it, else empty)."""
        if not self.reward_spec.ball_approach:
            return {}
        sim = self.match.sim
        bx, by = sim.ball_position[0].tolist()
        nearest: dict[Team, float] = {}
        for team, (x, y, _) in zip(self._robot_teams, sim.pose.tolist(), strict=True):
            distance = math.hypot(x - bx, y - by)
            if distance < nearest.get(team, math.inf):
                nearest[team] = distance
        return nearest

    # -- rendering ------------------------------------------------------------------------

    def render(self) -> NDArray[np.uint8] | None:
        """"rgb_array": the frame (H × W × 3 uint8); "human": shows it (if there is a display)."""
        if self.render_mode == "rgb_array":
            frame: NDArray[np.uint8] = self._get_renderer().render(self.match.view())
            return frame
        if self.render_mode == "human":
            self._show()
        return None

    def close(self) -> None:
        """Close the window, if any, and drop the renderer. The env opens no thread, process or
        network session (the match runs in-process), so nothing else is left behind."""
        if self._window is not None:
            self._window.close()
            self._window = None
        self._renderer = None

    def _get_renderer(self) -> Any:
        if self._renderer is None:
            from robosoccer.render import Renderer  # noqa: PLC0415  lazy: training without rendering needs no Pillow

            self._renderer = Renderer(self.match.pitch, self.config.robot, ball_radius=self.config.ball.radius)
        return self._renderer

    def _show(self) -> None:
        """Human mode: the frame in `robosoccer.render.window.LiveWindow`; without a display,
        nothing at all (one warning), so headless runs are unchanged."""
        window = self._window
        if window is None:
            if self._headless:
                return
            from robosoccer.render.window import LiveWindow, display_available  # noqa: PLC0415  lazy, as above

            reason = None if display_available() else "no display (set DISPLAY to see the match)"
            if reason is None:
                try:
                    window = self._window = LiveWindow(self._get_renderer(), f"robosoccer — {self.config.name}")
                except Exception as exc:  # no tkinter, or Tk cannot reach the display
                    reason = f"cannot open a window ({type(exc).__name__}: {exc})"
            if window is None:
                self._headless = True
                warnings.warn(f"render_mode='human' shows no window: {reason}", RuntimeWarning, stacklevel=3)
                return
        if not window.closed:  # closing the window by hand stops the showing, not the match
            window.show(self.match.view())

    # -- translation ----------------------------------------------------------------------

    def _match_seed(self, seed: int | None) -> int:
        if seed is not None:
            self._seeds = np.random.default_rng(seed)
            return int(seed)
        if self._seeds is None:
            self._seeds = np.random.default_rng(np.random.SeedSequence())
        return int(self._seeds.integers(0, 2**63 - 1))

    def _observations(self) -> dict[str, NDArray[np.float32]]:
        senses = self._senses
        rows = self.observation_layout.rows([senses[i] for i in self._rows])  # a new array every step
        return dict(zip(self.possible_agents, rows, strict=True))

    def _infos(
        self, events: list[Event], clipped_now: dict[str, bool], terms: dict[Team, dict[str, float]]
    ) -> dict[str, dict[str, Any]]:
        match = self.match
        c = match.counters
        shared = {
            "t": match.time,
            "mode": match.state.mode.value,
            "score": {"cyan": match.state.score[0], "magenta": match.state.score[1]},
            "events": tuple(e.to_dict() for e in events),
            "returns": {team.value: value for team, value in self._returns.items()},
            "end": self._end,
            "counters": {
                "strategy_errors": c.strategy_errors,
                "invalid_commands": c.invalid_commands,
                "timeouts": c.timeouts,
                "held_by_referee": c.held_by_referee,
                "per_robot_errors": dict(sorted(c.per_robot_errors.items())),
            },
        }
        return {
            agent: {
                **shared,
                "action_clipped": clipped_now[agent],
                "clipped_actions": self._clipped[agent],
                "reward_terms": terms[self._agent_team[agent]],
            }
            for agent in self.agents
        }
