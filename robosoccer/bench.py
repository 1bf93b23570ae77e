"""`robosoccer bench`: how fast the simulator runs, side by side with the physics engine's limit.

Every figure is measured several times in this process (or in a fresh child process where the
figure is about a process: peak memory, spawned strategies) and reported as the median with
its spread (min..max). Wall-clock time is only ever used here, never in the engine.

Figures (stable names in ``--json``):

- ``pymunk_step_us``: a bare ``space.step()`` of the 5v5 scene (robots, ball, walls, posts),
  no controllers — the floor our overhead sits on;
- ``engine_step_us``: the simulator's work in a 5v5 match (sensing, motion layers, physics,
  referee) per physics step, the strategies' own time left out; ``engine_to_pymunk`` its
  ratio to the bare step; ``match_step_us`` the same with the baseline strategies included;
- ``rtf_<match>_local``: real-time factor (simulated s per wall s) of headless matches;
- ``rtf_5v5_zenoh`` / ``rtf_5v5_zenoh_spawn``: the same over the zenoh link in lockstep
  (controllers in this process / one process each); ``rtf_5v5_zenoh_spawn_overlapped`` in the
  overlapped lockstep (``latency=1``: the controllers think while the physics steps);
- ``rtf_5v5_zenoh_secure``: in-process lockstep with ``--secure`` (credentials, access control);
  ``secure_to_open_5v5`` its ratio to the open link, the two run alternately in pairs;
- ``env_steps_per_s``: PettingZoo parallel env steps per second, 3v3, random actions;
- ``peak_rss_mb_5v5``: peak resident memory of a process playing a 5v5 match;
- ``us_per_robot_decision_<match>``: engine µs per robot per decision (constant cost per
  robot means this stays flat from 5v5 to 11v11).
"""

from __future__ import annotations

import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import strategies
from robosoccer.match_config import load_match


@dataclass(frozen=True, slots=True)
class Figure:
    """One measured figure: median and spread of its repetitions."""

    name: str
    unit: str
    median: float
    low: float
    high: float
    runs: int
    note: str = ""

    def to_json(self) -> dict[str, Any]:
        """The figure as JSON values (a figure that could not be measured has nulls: strict
        JSON has no NaN)."""

        def number(value: float) -> float | None:
            return None if math.isnan(value) else value

        return {
            "unit": self.unit,
            "median": number(self.median),
            "min": number(self.low),
            "max": number(self.high),
            "runs": self.runs,
            "note": self.note,
        }


def _figure(name: str, unit: str, values: list[float], note: str = "") -> Figure:
    return Figure(name, unit, statistics.median(values), min(values), max(values), len(values), note)


def _time(fn: Callable[[], None]) -> float:
    started = time.perf_counter()
    fn()
    return time.perf_counter() - started


def pymunk_step_us(steps: int) -> float:
    """µs per bare pymunk step of the 5v5 scene at rest-to-moving (no controllers)."""
    from robosoccer.match import Match

    match = Match(load_match("5v5"), 0)
    world = match.sim.world
    dt = 1.0 / match.config.rates.physics_hz
    for i in range(match.sim.n):  # something to collide and integrate
        world.set_robot_velocity(i, 1.0 * math.cos(i), 1.0 * math.sin(i))
    world.step(dt)

    def run() -> None:
        for _ in range(steps):
            world.step(dt)

    return _time(run) / steps * 1e6


@dataclass(frozen=True, slots=True)
class MatchTiming:
    """Wall time of a stretch of a match (strategies called in process), split by phase."""

    wall: float
    """Everything, s."""
    engine: float
    """Phases *sense* and *act*/*referee*/*restart* (`Match.observe`, `Match.apply`): the
    simulator's own work, without the strategies, s."""
    sim_seconds: float
    physics_steps: int
    robot_decisions: int


def match_run(name: str, seconds: float, warmup: float = 2.0) -> MatchTiming:
    """Time ``seconds`` of a match (team vs chaser, after ``warmup`` s), phase by phase."""
    from robosoccer.match import Match
    from robosoccer.runner import Runner

    config = load_match(name)
    match = Match(config, 0)
    robots = match.robots
    runner = Runner.of(["team" if robot.team.value == "cyan" else "chaser" for robot in robots])
    runner.reset([match.info(r) for r in robots], [match.strategy_rng(i) for i in range(len(robots))])

    while match.time < warmup - 1e-9 and not match.done:
        match.apply(runner.decide(match.observe()))
    start_sim, start_steps, start_decisions = match.time, match.sim.steps, match.decisions
    clock = time.perf_counter
    engine = 0.0
    started = clock()
    while match.time < warmup + seconds - 1e-9 and not match.done:
        t0 = clock()
        senses = match.observe()
        t1 = clock()
        commands = runner.decide(senses)
        t2 = clock()
        match.apply(commands)
        engine += (t1 - t0) + (clock() - t2)
    wall = clock() - started
    decisions = (match.decisions - start_decisions) * len(match.robots)
    return MatchTiming(wall, engine, match.time - start_sim, match.sim.steps - start_steps, decisions)


def run_match_rtf(name: str, seconds: float, **kwargs: Any) -> float:
    """Real-time factor of `robosoccer.play.run_match` (record included) for ``seconds``."""
    from robosoccer.play import run_match

    with tempfile.TemporaryDirectory() as tmp:
        result = run_match(load_match(name), 0, duration=seconds, record=Path(tmp) / "b.rsrec", **kwargs)
    return result.realtime_factor


def secure_cost(seconds: float, pairs: int) -> tuple[list[float], list[float]]:
    """Real-time factors of 5v5 over zenoh (controllers in process) without and with ``--secure``,
    measured alternately (open, secure, open, ...) so both see the same machine."""
    from robosoccer.transport.config import LinkConfig

    opened, closed = [], []
    with tempfile.TemporaryDirectory() as folder:
        secure = LinkConfig(transport="zenoh", secure=str(Path(folder) / "secure"))
        for _ in range(pairs):
            opened.append(run_match_rtf("5v5", seconds, link=LinkConfig(transport="zenoh")))
            closed.append(run_match_rtf("5v5", seconds, link=secure))
    return opened, closed


def isolation_rtfs(seconds: float, reps: int) -> tuple[list[float], list[float], list[float]]:
    """Real-time factors of 5v5 (``--transport local``) with all ten controllers as user specs
    (path copies of the ``team`` and ``chaser`` baselines, so not registered names): out of
    process with a worker per robot (the default: ten worker processes), with a worker per team
    (``--worker-per team``: two), and in process (``--trust``), alternated in this one run,
    worker start-up not counted. Returns (per robot, per team, in process)."""
    from robosoccer.isolation import Limits
    from robosoccer.transport.config import LinkConfig

    specs = {
        "cyan": f"{Path(strategies.team.__file__)}:TeamPlay",
        "magenta": f"{Path(strategies.chaser.__file__)}:Chaser",
    }
    per_robot: list[float] = []
    per_team: list[float] = []
    trusted: list[float] = []
    modes: tuple[tuple[list[float], dict[str, bool]], ...] = (
        (per_robot, {}), (per_team, {"per_team": True}), (trusted, {"trust": True}),
    )
    for _ in range(reps):
        for values, limits in modes:
            with tempfile.TemporaryDirectory() as tmp:
                link = LinkConfig(isolation=Limits(log_dir=Path(tmp), **limits))
                values.append(run_match_rtf("5v5", seconds, link=link, cyan=specs["cyan"], magenta=specs["magenta"]))
    return per_robot, per_team, trusted


def peak_rss_mb(name: str, seconds: float) -> float:
    """Peak resident memory (MB) of a fresh process playing ``seconds`` of a match."""
    with tempfile.TemporaryDirectory() as tmp:
        code = (
            "import resource, sys\n"
            "from pathlib import Path\n"
            "from robosoccer.match_config import load_match\n"
            "from robosoccer.play import run_match\n"
            f"run_match(load_match({name!r}), 0, duration={seconds}, record=Path({tmp!r}) / 'm.rsrec')\n"
            "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
        )
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=600)
    return int(out.stdout.strip().splitlines()[-1]) / 1024.0


def env_steps_per_s(steps: int) -> float:
    """PettingZoo parallel env steps per second, 3v3, uniformly random actions (drawn before
    the clock starts: gymnasium's sampler costs about as much as a step, and a trained policy
    does not use it), after 50 warm-up steps."""
    from robosoccer.env import parallel_env

    env = parallel_env(match="3v3")
    try:
        env.reset(seed=0)
        agents = list(env.agents)
        for agent in agents:
            env.action_space(agent).seed(0)
        warmup = 50
        plan = [{agent: env.action_space(agent).sample() for agent in agents} for _ in range(steps + warmup)]

        def play(actions_list: list[dict[str, Any]]) -> None:
            for actions in actions_list:
                _, _, terminations, truncations, _ = env.step(actions)
                if not env.agents or any(terminations.values()) or any(truncations.values()):
                    env.reset(seed=1)

        play(plan[:warmup])  # first calls compile and fill caches
        return steps / _time(lambda: play(plan[warmup:]))
    finally:
        env.close()


def bench(quick: bool = False, progress: Callable[[str], None] | None = None) -> dict[str, Figure]:
    """Measure every figure; ``quick`` shortens runs and repetitions (~1 min instead of ~4)."""
    reps = 3 if quick else 5
    seconds = 10.0 if quick else 30.0
    figures: dict[str, Figure] = {}

    def note(text: str) -> None:
        if progress is not None:
            progress(text)

    note("bare pymunk step")
    figures["pymunk_step_us"] = _figure("pymunk_step_us", "µs", [pymunk_step_us(3000) for _ in range(reps)])
    note("engine per physics step (5v5)")
    engine, whole = [], []
    per_robot: dict[str, list[float]] = {"5v5": [], "11v11": []}
    for _ in range(reps):
        run = match_run("5v5", seconds / 2)
        engine.append(run.engine / run.physics_steps * 1e6)
        whole.append(run.wall / run.physics_steps * 1e6)
        per_robot["5v5"].append(run.engine / run.robot_decisions * 1e6)
    figures["engine_step_us"] = _figure(
        "engine_step_us", "µs", engine, "motion layers, physics, sensing, referee amortised; no strategies"
    )
    ratio = [e / figures["pymunk_step_us"].median for e in engine]
    figures["engine_to_pymunk"] = _figure("engine_to_pymunk", "×", ratio)
    figures["match_step_us"] = _figure("match_step_us", "µs", whole, "engine + the baseline strategies in process")
    for name in ("1v1", "3v3", "5v5", "11v11"):
        note(f"real-time factor {name} (local)")
        figures[f"rtf_{name}_local"] = _figure(
            f"rtf_{name}_local", "× real time", [run_match_rtf(name, seconds) for _ in range(reps)]
        )
    for _ in range(reps):
        run = match_run("11v11", seconds / 2)
        per_robot["11v11"].append(run.engine / run.robot_decisions * 1e6)
    for name, values in per_robot.items():
        figures[f"us_per_robot_decision_{name}"] = _figure(
            f"us_per_robot_decision_{name}", "µs", values, "engine µs per robot per decision"
        )
    from robosoccer.transport.config import LinkConfig

    for label, link, what in (
        ("rtf_5v5_zenoh", LinkConfig(transport="zenoh"), "lockstep, controllers in process"),
        ("rtf_5v5_zenoh_spawn", LinkConfig(transport="zenoh", spawn=True), "lockstep, 10 processes"),
        (
            "rtf_5v5_zenoh_spawn_overlapped",
            LinkConfig(transport="zenoh", spawn=True, latency=1),
            "overlapped lockstep (--latency 1), 10 processes",
        ),
    ):
        note(f"real-time factor 5v5 over zenoh: {what}")
        values = [run_match_rtf("5v5", seconds, link=link) for _ in range(max(2, reps - 2))]
        figures[label] = _figure(label, "× real time", values, f"{what}; process start-up not counted")
    note("real-time factor 5v5 over zenoh: open and --secure, alternately")
    opened, closed = secure_cost(seconds, max(2, reps - 2))
    figures["rtf_5v5_zenoh_secure"] = _figure(
        "rtf_5v5_zenoh_secure", "× real time", closed, "lockstep, controllers in process, --secure"
    )
    figures["secure_to_open_5v5"] = _figure(
        "secure_to_open_5v5", "×", [c / o for o, c in zip(opened, closed, strict=True)],
        "rtf with --secure over rtf without, each pair run back to back",
    )
    note("real-time factor 5v5 with user strategies: isolated vs --trust")  # isolation's cost
    isolated, teamed, trusted = isolation_rtfs(seconds, max(2, reps - 2))
    figures["rtf_5v5_isolated"] = _figure(
        "rtf_5v5_isolated", "× real time", isolated,
        "a worker per robot: 10 processes (shared memory), user-spec baselines",
    )
    figures["rtf_5v5_isolated_per_team"] = _figure(
        "rtf_5v5_isolated_per_team", "× real time", teamed, "a worker per team (--worker-per team): 2 processes"
    )
    figures["rtf_5v5_trusted"] = _figure("rtf_5v5_trusted", "× real time", trusted, "the same specs with --trust")
    figures["isolation_rtf_ratio"] = _figure(
        "isolation_rtf_ratio", "×", [a / b for a, b in zip(isolated, trusted, strict=True)],
        "a worker per robot / in process, run side by side",
    )
    figures["isolation_per_team_rtf_ratio"] = _figure(
        "isolation_per_team_rtf_ratio", "×", [a / b for a, b in zip(teamed, trusted, strict=True)],
        "a worker per team / in process, run side by side (goal >= 0.5)",
    )
    note("PettingZoo env steps per second (3v3, random actions)")
    try:
        figures["env_steps_per_s"] = _figure(
            "env_steps_per_s", "steps/s", [env_steps_per_s(300 if quick else 1000) for _ in range(reps)],
            "random actions drawn beforehand",
        )
    except ImportError as exc:
        figures["env_steps_per_s"] = Figure(
            "env_steps_per_s", "steps/s", math.nan, math.nan, math.nan, 0, f"unavailable: {exc}"
        )
    note("peak memory of a 5v5 match")
    figures["peak_rss_mb_5v5"] = _figure(
        "peak_rss_mb_5v5", "MB", [peak_rss_mb("5v5", seconds) for _ in range(2 if quick else 3)]
    )
    return figures


def machine() -> dict[str, Any]:
    """What the figures were measured on."""
    return {
        "python": platform.python_version(),
        "machine": platform.machine(),
        "cpus": os.cpu_count(),
        "numpy": np.__version__,
        "platform": platform.platform(terse=True),
    }


def report(figures: dict[str, Figure]) -> str:
    """The figures as a text table."""
    lines = [f"{'figure':32} {'median':>10} {'min':>10} {'max':>10}  unit"]
    for fig in figures.values():
        lines.append(f"{fig.name:32} {fig.median:10.2f} {fig.low:10.2f} {fig.high:10.2f}  {fig.unit} {fig.note}")
    return "\n".join(lines)


def to_json(figures: dict[str, Figure], elapsed: float) -> str:
    return json.dumps(
        {
            "figures": {name: fig.to_json() for name, fig in figures.items()},
            "machine": machine(),
            "wall_seconds": round(elapsed, 1),
        }
    )
