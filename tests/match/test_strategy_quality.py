"""Real soccer, not random motion: the baselines score against idle and `team` outplays `chaser`.

Short samples (two minutes of 3v3) of what the closing note reports over full matches; the
engine is deterministic, so these are fixed outcomes that change only when play changes.
"""

from __future__ import annotations

from pathlib import Path

from robosoccer.match_config import load_match
from robosoccer.play import run_match


def test_team_scores_against_idle(tmp_path: Path) -> None:
    result = run_match(load_match("3v3"), 0, duration=120.0, cyan="team", magenta="idle", record=tmp_path / "m.rsrec")
    assert result.score["cyan"] >= 2
    assert result.score["magenta"] == 0


def test_chaser_scores_against_idle_on_every_seed(tmp_path: Path) -> None:
    # The chaser drives through whoever stands between it and the ball: against idle robots it
    # gives away about four pushing fouls in two minutes, so it scores 1-3 goals (seeds 0-5 with
    # the battery model: 1, 2, 2, 1, 1, 3) and one seed's count says little.
    for seed in range(3):
        result = run_match(
            load_match("3v3"), seed, duration=120.0, cyan="chaser", magenta="idle", record=tmp_path / f"{seed}.rsrec"
        )
        assert result.score["cyan"] >= 1, seed
        assert result.score["magenta"] == 0, seed


def test_team_outscores_chaser_over_three_seeds(tmp_path: Path) -> None:
    team = chaser = 0
    for seed in range(3):
        result = run_match(
            load_match("3v3"), seed, duration=120.0, cyan="team", magenta="chaser", record=tmp_path / f"{seed}.rsrec"
        )
        team += result.score["cyan"]
        chaser += result.score["magenta"]
    assert team > chaser
