"""train → evaluate → play through the real command line, on a tiny budget; and the lean install."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from learn_kit import needs_rl, robosoccer


@needs_rl
def test_train_then_evaluate_then_play_the_policy(tmp_path: Path) -> None:
    out = tmp_path / "run"
    trained = robosoccer("train", "academy/empty_goal", "--steps", "256", "--out", str(out), "--seed", "3",
                         "--json", "--quiet")
    assert trained.returncode == 0, trained.stderr
    result = json.loads(trained.stdout)
    assert result["steps"] == 256 and result["scenario"] == "academy/empty_goal" and not result["interrupted"]
    for name in ("policy.zip", "model.zip", "progress.csv", "episodes.csv", "run.json"):
        assert (out / name).is_file(), name
    with (out / "episodes.csv").open(encoding="utf-8") as handle:
        assert next(csv.reader(handle)) == ["steps", "return", "length", "scored", "end"]
    assert json.loads((out / "run.json").read_text())["result"]["policy"] == str(out / "policy.zip")

    evaluated = robosoccer("evaluate", str(out / "policy.zip"), "--scenario", "academy/empty_goal",
                           "--episodes", "2", "--seed", "5", "--json")
    assert evaluated.returncode == 0, evaluated.stderr
    report = json.loads(evaluated.stdout)
    assert report["episodes"] == 2 and 0.0 <= report["score_rate"] <= 1.0
    assert 1 <= report["mean_length"] <= 375 and sum(report["ends"].values()) == 2
    assert {"mean_return", "mean_seconds"} <= set(report)

    played = robosoccer("play", "1v1", "--cyan", f"policy:{out / 'policy.zip'}", "--transport", "local",
                        "--duration", "6", "--quiet", "--json", "--record", str(tmp_path / "m.rsrec"))
    assert played.returncode == 0, played.stderr
    summary = json.loads(played.stdout)
    assert summary["counters"]["strategy_errors"] == 0 and summary["sim_seconds"] >= 6.0


def test_evaluate_random_needs_no_extra_and_repeats_by_seed() -> None:
    runs = [robosoccer("evaluate", "random", "--scenario", "academy/empty_goal", "--episodes", "2", "--seed", "1",
                       "--json", rl=False) for _ in range(2)]
    assert runs[0].returncode == 0, runs[0].stderr
    assert runs[0].stdout == runs[1].stdout
    assert json.loads(runs[0].stdout)["policy"] == "random"


def test_without_the_extra_train_evaluate_and_policy_say_how_to_install_it(tmp_path: Path) -> None:
    policy = tmp_path / "policy.zip"
    policy.write_bytes(b"PK")
    for args in (
        ("train", "academy/empty_goal", "--steps", "10", "--out", str(tmp_path / "run")),
        ("evaluate", str(policy), "--scenario", "academy/empty_goal"),
        ("play", "1v1", "--cyan", f"policy:{policy}", "--transport", "local", "--duration", "1", "--quiet",
         "--record", str(tmp_path / "m.rsrec")),
    ):
        result = robosoccer(*args, rl=False)
        assert result.returncode == 2, (args, result.stderr)
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and 'pip install -e ".[rl]"' in lines[0], (args, result.stderr)
    assert not (tmp_path / "run").exists()


def test_play_runs_without_the_extra(tmp_path: Path) -> None:
    result = robosoccer("play", "1v1", "--transport", "local", "--duration", "2", "--quiet", "--record",
                        str(tmp_path / "m.rsrec"), rl=False)
    assert result.returncode == 0, result.stderr


def test_a_bad_scenario_or_budget_is_one_line(tmp_path: Path) -> None:
    for args, words in (
        (("train", "academy/nothing", "--steps", "10", "--out", str(tmp_path / "a")), "no match file"),
        (("train", "3v3", "--steps", "10", "--out", str(tmp_path / "b")), "one learning team"),
        (("train", "academy/empty_goal", "--steps", "0"), "--steps"),
        (("evaluate", "random", "--scenario", "academy/empty_goal", "--episodes", "0"), "--episodes"),
    ):
        result = robosoccer(*args)
        assert result.returncode == 2, (args, result.stderr)
        assert len(result.stderr.strip().splitlines()) == 1 and words in result.stderr, (args, result.stderr)
