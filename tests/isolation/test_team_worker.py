"""A worker per team (``--worker-per team``): one process answers for a team's robots.

What it keeps of a worker per robot: a fault a strategy makes in Python (it raises, returns
garbage, forges a command) costs only its robot — the record is byte for byte the one of a
worker per robot. What it gives up: a fault that takes the process (here ``os._exit``) costs
every robot of the team, and nothing else. Real ``robosoccer play`` subprocesses and real workers.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from robosoccer.command import Command
from robosoccer.isolation import Limits
from robosoccer.match import Match
from robosoccer.match_config import load_match
from robosoccer.record import read_record
from robosoccer.runner import Runner
from robosoccer.verification import verify

HERE = Path(__file__).resolve().parent
FAULTY = HERE / "faulty.py"


def _play(folder: Path, name: str, match: str, cyan: str, magenta: str, *flags: str) -> tuple[dict, Path]:
    record = folder / f"{name}.rsrec"
    argv = [
        sys.executable, "-m", "robosoccer", "play", str(HERE / match), "--duration", "3", "--json", "--quiet",
        "--cyan", f"{FAULTY}:{cyan}", "--magenta", f"{FAULTY}:{magenta}", "--record", str(record),
        "--transport", "local", "--start-budget", "60", *flags,
    ]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=300, cwd=folder, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.splitlines()
    assert len(lines) == 1, done.stdout[:500]
    return json.loads(lines[0]), record


def test_a_team_s_robots_share_one_worker(tmp_path: Path) -> None:
    match = Match(load_match(str(HERE / "2v2.toml")), 0)
    spec = f"{FAULTY}:Good"
    robots = match.robots
    runner = Runner.of([spec] * len(robots), Limits(log_dir=tmp_path, per_team=True, start=60.0),
                       labels=[f"{r.team.value}/{r.number}" for r in robots],
                       logs=[tmp_path / f"{r.team.value}.log" for r in robots], teams=[r.team.value for r in robots])
    try:
        assert len(runner._all_workers) == 2 and runner.isolated == [True] * len(robots)
        runner.reset([match.info(r) for r in robots], [match.strategy_rng(i) for i in range(len(robots))])
        for _ in range(12):
            answers = runner.decide(match.observe())
            match.apply(answers)
        assert answers == [Command(1, 0.0, 100.0)] * len(robots)
        assert [s.decisions for s in runner.stats] == [12] * len(robots)
    finally:
        runner.close()
    assert all(w.process.returncode == 0 for w in runner._all_workers)


def test_faults_made_in_python_cost_only_their_robot_as_with_a_worker_per_robot(tmp_path: Path) -> None:
    # cyan's six robots raise, exit, interrupt, return garbage, forge NaN, forge state 99
    robot, _ = _play(tmp_path, "robot", "6v6.toml", "ByRobot", "Good", "--budget", "5")
    team, record = _play(tmp_path, "team", "6v6.toml", "ByRobot", "Good", "--budget", "5", "--worker-per", "team")
    assert record.read_bytes() == (tmp_path / "robot.rsrec").read_bytes()
    faults = [e for e in team["events"] if e["kind"] == "strategy_fault"]
    assert sorted(e["robot"] for e in faults) == list(range(6)) and {e["team"] for e in faults} == {"cyan"}
    assert team["counters"]["strategies"]["cyan"]["faults"] == robot["counters"]["strategies"]["cyan"]["faults"]


def test_a_fault_that_takes_the_process_costs_the_whole_team_and_nothing_else(tmp_path: Path) -> None:
    summary, record = _play(tmp_path, "crash", "2v2.toml", "Good", "ByRobotTeam", "--worker-per", "team")
    assert summary["sim_seconds"] == 3.0
    crashes = [e for e in summary["events"] if e["kind"] == "strategy_fault"]
    assert sorted((e["team"], e["robot"]) for e in crashes) == [("magenta", 0), ("magenta", 1)]
    assert all(e["detail"].startswith("crash") for e in crashes)
    checked = verify(record)
    assert checked.ok, checked.message
    ticks = [e["commands"] for e in read_record(record).entries if e["k"] == "tick"]
    assert all(c[2][0] == 0.0 and c[3][0] == 0.0 for c in ticks[12:]), "magenta idles from the crash on"
    assert any(c[0][0] != 0.0 for c in ticks[12:]) and any(c[1][0] != 0.0 for c in ticks[12:]), "cyan plays on"


def test_a_worker_per_team_needs_the_local_transport(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "robosoccer", "play", "1v1", "--duration", "1", "--worker-per", "team"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert "--worker-per team needs --transport local" in done.stderr
    assert not (tmp_path / "records").exists()
