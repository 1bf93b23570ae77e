"""The engine's side of a worker: what it believes of a reply, its limits, its flags, its bench figure."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest

from robosoccer.bench import isolation_rtfs
from robosoccer.command import Command
from robosoccer.fault import Fault
from robosoccer.isolation import Limits
from robosoccer.isolation.channel import COMMAND, FAULT
from robosoccer.isolation.player import WorkerPlayer
from robosoccer.match import Match
from robosoccer.match_config import load_match
from robosoccer.runner import Runner


def test_a_reply_is_believed_only_as_far_as_it_checks_out(tmp_path: Path) -> None:
    player = WorkerPlayer("idle", Limits(start=60.0), "cyan/0", tmp_path / "w.log")  # a real worker process
    worker = player.worker
    try:
        worker._seq = 2  # a decision, not the reset
        assert worker._judge(0, COMMAND, (1, 90.0, 100.0, 1, 0.0), 0, "") == Command(1, 90.0, 100.0, True)
        nan = worker._judge(0, COMMAND, (1, math.nan, 100.0, 0, 0.0), 0, "")
        assert nan == Fault("invalid_command", "invalid Command: heading_deg must be finite, got nan")
        assert worker._judge(0, COMMAND, (99, 0.0, 0.0, 0, 0.0), 0, "").kind == "invalid_command"
        assert worker._judge(0, COMMAND, (1, 0.0, 0.0, 7, 0.0), 0, "").kind == "invalid_command"
        assert worker._judge(0, FAULT, (0, 0.0, 0.0, 0, 0.0), 250, "x").kind == "invalid_command"
        assert worker._judge(0, 9, (0, 0.0, 0.0, 0, 0.0), 0, "").kind == "invalid_command"
        assert worker._judge(0, FAULT, (0, 0.0, 0.0, 0, 0.0), 3, "killed").kind == "crash"
    finally:
        player.close()
    assert player.process.returncode is not None, "close() ends the worker"


def test_a_worker_answers_through_the_runner_and_ends_with_it(tmp_path: Path) -> None:
    match = Match(load_match("1v1"), 0)
    spec = f"{Path(__file__).with_name('faulty.py')}:Good"
    runner = Runner.of([spec, "chaser"], Limits(log_dir=tmp_path, start=60.0), labels=["cyan/0", "magenta/0"],
                       logs=[tmp_path / "c.log", None])
    try:
        assert runner.isolated == [True, False]
        runner.reset([match.info(r) for r in match.robots], [match.strategy_rng(i) for i in range(2)])
        for _ in range(15):
            answers = runner.decide(match.observe())
            match.apply(answers)
        assert answers[0] == Command(1, 0.0, 100.0)
        assert runner.stats[0].decisions == 15 and runner.stats[0].timed == 15
    finally:
        runner.close()
    worker = runner._players[0]
    assert isinstance(worker, WorkerPlayer) and worker.process.returncode == 0


@pytest.mark.parametrize("bad", [{"budget": 0.0}, {"budget": math.nan}, {"start": math.inf}, {"memory_mib": 10}])
def test_silly_limits_are_refused(bad: dict[str, float]) -> None:
    with pytest.raises(ValueError):
        Limits(**bad)  # type: ignore[arg-type]


@pytest.mark.parametrize("flag", [["--budget", "nan"], ["--budget", "0"], ["--memory", "10"], ["--memory", "x"]])
def test_a_silly_flag_is_one_line_and_exit_2(flag: list[str], tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "robosoccer", "play", "1v1", "--duration", "1", *flag],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not (tmp_path / "records").exists()


def test_the_bench_figure_runs_all_three_ways() -> None:
    isolated, teamed, trusted = isolation_rtfs(0.5, 1)
    assert len(isolated) == len(teamed) == len(trusted) == 1 and min(isolated + teamed + trusted) > 0
