"""The set-piece rules in real matches, from scripted scenes placed through the public scene
injection (`robosoccer.scene.FixedScene`): the 7 s rule, the double touch, a penalty kick."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from referee import Referee
from referee.shootout import MAX_KICKS
from robosoccer.command import Command
from robosoccer.config import override
from robosoccer.game import EventKind, GameState, PlayMode, Team
from robosoccer.match import Match
from robosoccer.match_config import MatchConfig, load_match
from robosoccer.record.reader import read_record
from robosoccer.scene import FixedScene, Scene
from robosoccer.verification import verify

CYAN, MAGENTA = Team.CYAN, Team.MAGENTA
SPOT = (1.0, 1.0)
FREE_KICK = GameState(mode=PlayMode.FREE_KICK, next_mode=None, restart_team=CYAN, restart_spot=SPOT, ball_start=SPOT)
"""Cyan's free kick at (1, 1), the start signal just given."""


def _config(**events: str) -> MatchConfig:
    """The 1v1 match with robots built exactly to the drawing: these scripted scenes test the
    referee, and a manufacturing spread (issue 18) can steer the chasing robot past the ball."""
    ideal = override(load_match("1v1"), {"robot": {"spread": {"enabled": False}}})
    return override(ideal, {"rules": {"events": events}}) if events else ideal


def _free_kick(config: MatchConfig) -> Match:
    """Cyan 0 with its front at the ball, facing +x; magenta 0 far away."""
    reach = config.robot.radius + config.ball.radius
    poses = {(CYAN, 0): (SPOT[0] - reach + 0.01, SPOT[1], 0.0), (MAGENTA, 0): (-3.0, -2.0, 0.0)}
    return Match(config, 0, FixedScene(Scene.of(SPOT, poses, FREE_KICK)))


def _seconds(match: Match, seconds: float) -> None:
    """Both robots stand (state 0) for ``seconds``."""
    for _ in range(round(seconds * match.config.rates.decision_hz)):
        match.apply([Command(0), Command(0)])


@pytest.mark.parametrize("verdict", ["accept", "ignore"])
def test_a_restart_not_taken_in_7_s_is_in_play_and_the_defenders_may_play(verdict: str) -> None:
    match = _free_kick(_config(restart_timeout=verdict))
    _seconds(match, 6.9)
    assert match.state.mode is PlayMode.FREE_KICK and not match.referee.may_touch_ball(MAGENTA)
    _seconds(match, 0.3)
    timeouts = [e for e in match.events if e.kind == EventKind.RESTART_TIMEOUT]
    if verdict == "ignore":
        assert timeouts == [] and match.state.mode is PlayMode.FREE_KICK, "switched off: the restart waits"
        return
    (event,) = timeouts
    assert event.team is CYAN and event.t == pytest.approx(7.0, abs=0.03)
    assert match.state.mode is PlayMode.PLAY and match.referee.may_touch_ball(MAGENTA)


def _kick_and_chase(match: Match) -> None:
    """Cyan 0 seats the ball, kicks it softly, then drives after it with the handler on."""
    for k in range(200):
        if k < 10:
            cyan = Command(0, handler=True)
        elif k < 12:
            cyan = Command(0, handler=True, kick=0.3)
        else:
            cyan = Command(1, 0.0, 350.0, handler=True)
        match.apply([cyan, Command(0)])
        if match.state.mode is PlayMode.STOPPED:
            return


@pytest.mark.parametrize("verdict", ["accept", "ignore"])
def test_the_free_kick_taker_touching_again_before_anyone_else_is_a_foul(verdict: str) -> None:
    match = _free_kick(_config(double_touch=verdict))
    _kick_and_chase(match)
    kinds = [e.kind for e in match.events if e.kind not in ("touch",)]
    assert kinds[:1] == ["restart_taken"], kinds
    if verdict == "ignore":
        # Play goes on: the taker keeps the ball (or runs it into the goal, which ends the chase).
        assert EventKind.DOUBLE_TOUCH not in kinds
        assert match.state.mode is PlayMode.PLAY or kinds[1:2] == [EventKind.GOAL], kinds
        return
    (foul,) = [e for e in match.events if e.kind == EventKind.DOUBLE_TOUCH]
    assert (foul.team, foul.robot) == (CYAN, 0)
    assert (match.state.mode, match.state.next_mode, match.state.restart_team) == (
        PlayMode.STOPPED,
        PlayMode.FREE_KICK,
        MAGENTA,
    )


def test_a_penalty_kick_in_a_match() -> None:
    """Cyan's penalty on the 1v1 pitch: the referee's placement (ball on magenta's mark, the kicker
    behind it, magenta's keeper on its goal line), the start signal, the kick: the ball is in play
    once kicked and the keeper may save it."""
    config = load_match("1v1")
    pitch = config.pitch_spec()
    referee = Referee(pitch, config.rules, {CYAN: 1, MAGENTA: 1}, bodies=config.bodies())
    mark = pitch.penalty_mark(1)
    pending = GameState(mode=PlayMode.STOPPED, next_mode=PlayMode.PENALTY, restart_team=CYAN, restart_spot=mark)
    ball, poses = referee.placements(pending)
    assert ball == mark and poses[(MAGENTA, 0)][0] == pytest.approx(pitch.half_length - config.robot.radius - 0.01)
    match = Match(config, 0, FixedScene(Scene.of(ball, poses, pending)))
    _seconds(match, config.rules.restart_delay + 0.1)
    assert match.state.mode is PlayMode.PENALTY and match.referee.may_touch_ball(MAGENTA), "the keeper may save"
    for k in range(150):  # creep onto the ball, seat it, shoot straight at the goal
        cyan = Command(1, 0.0, 40.0, handler=True) if k < 40 else Command(0, handler=True, kick=1.0 if k < 45 else 0.0)
        match.apply([cyan, Command(0)])
    kinds = [e.kind for e in match.events]
    assert kinds[0] == "restart_signal" and (match.events[0].x, match.events[0].y) == pytest.approx(mark)
    assert "restart_taken" in kinds, kinds
    assert EventKind.GOAL in kinds or (MAGENTA, 0) in {(e.team, e.robot) for e in match.events if e.kind == "touch"}


def test_a_drawn_knock_out_match_ends_in_a_shoot_out_in_play_its_json_and_its_record(tmp_path: Path) -> None:
    """Two idle teams draw 0-0 and miss every kick: the shoot-out runs to the simulator's cap and
    ends drawn; `play` says so, --json and the record's summary carry it, and replay --verify
    re-simulates it."""
    match = tmp_path / "cup.toml"
    match.write_text(
        'players = 1\npitch = "msl_min"\n\n[rules]\nhalf_duration = 1.0\nrestart_delay = 0.2\n'
        "restart_timeout = 1.0\nknockout = true\n"
    )
    record = tmp_path / "cup.rsrec"
    play = [sys.executable, "-m", "robosoccer.cli", "play", str(match), "--cyan", "idle", "--magenta", "idle"]
    out = subprocess.run(
        [*play, "--transport", "local", "--quiet", "--json", "--record", str(record)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    result = json.loads(out.stdout)
    assert result["score"] == {"cyan": 0, "magenta": 0}
    assert result["shootout"] == {"cyan": 0, "magenta": 0, "kicks": [MAX_KICKS, MAX_KICKS]} and result["winner"] is None
    kicks = [e for e in result["events"] if e["kind"] == "shootout_kick"]
    assert len(kicks) == 2 * MAX_KICKS and {e["detail"] for e in kicks} == {"miss"}
    assert [e["team"] for e in kicks[:4]] == ["cyan", "magenta", "cyan", "magenta"]
    end = read_record(record).end
    assert end is not None and end["summary"]["shootout"] == result["shootout"] and end["summary"]["winner"] is None
    assert verify(record).ok
    text = subprocess.run(
        [*play, "--transport", "local", "--quiet", "--record", str(tmp_path / "again.rsrec")],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert "cup seed 0: cyan 0 – 0 magenta, penalties 0 – 0, drawn" in text.stdout
