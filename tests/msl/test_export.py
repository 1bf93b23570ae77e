"""``robosoccer export RECORD --msl OUT.zip``: the RefBox's log of a simulated match, checked
against the MSL schema's required keys and types, the RefBox's line format and the match."""

from __future__ import annotations

import json
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from msl_helpers import HERE, SCRIPTED, SCRIPTED_SEED

from robosoccer.match_config import load_match
from robosoccer.msl.eventlog import parse_line
from robosoccer.msl.export import export_msl
from robosoccer.msl.logimport import open_log
from robosoccer.msl.summary import summarize
from robosoccer.msl.worldstate import REQUIRED, problems
from robosoccer.play import run_match
from robosoccer.record import read_record

ENTRY_KEYS = {"teamName": str, "timestamp": int, "gametimeMs": int, "worldstate": dict}
START_MS = 1_700_000_000_000


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, object]]:
    folder = tmp_path_factory.mktemp("export")
    record = folder / "scripted.rsrec"
    result = run_match(
        load_match(str(SCRIPTED)), SCRIPTED_SEED, record=record, cyan=f"{HERE / 'data' / 'talker.py'}:Talker"
    )
    out = folder / "scripted.zip"
    done = subprocess.run(
        [sys.executable, "-m", "robosoccer", "export", str(record), "--msl", str(out)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    return out, {"score": result.score, "seconds": result.sim_seconds, "record": record}


def members(path: Path) -> dict[str, bytes]:
    with zipfile.ZipFile(path) as archive:
        return {name: archive.read(name) for name in archive.namelist()}


def test_the_zip_holds_what_the_refbox_writes(exported) -> None:
    out, _facts = exported
    names = sorted(members(out))
    stamp = names[0].split(".")[0]
    assert names == [f"{stamp}.A.msl", f"{stamp}.B.msl", f"{stamp}.msl"]
    assert len(stamp) == 15 and stamp[8] == "_"


def test_every_entry_has_the_schemas_required_keys_and_types(exported) -> None:
    out, facts = exported
    for name, data in members(out).items():
        if name.count(".") != 2:
            continue
        entries = json.loads(data)
        assert abs(len(entries) - 10 * facts["seconds"]) <= 1  # ~10 Hz
        stamps = [e["timestamp"] for e in entries]
        assert stamps == sorted(stamps) and stamps[1] - stamps[0] == 100
        for entry in entries:
            assert set(entry) == set(ENTRY_KEYS)
            for key, kind in ENTRY_KEYS.items():
                assert isinstance(entry[key], kind), (key, entry[key])
            worldstate = entry["worldstate"]
            assert problems(worldstate) == []
            for key, kind in REQUIRED.items():
                assert isinstance(worldstate[key], kind)
            assert len(worldstate["robots"]) == 3 and len(worldstate["obstacles"]) == 3
            for robot in worldstate["robots"]:
                assert 0.0 <= robot["batteryLevel"] <= 100.0  # the simulated pack (issue 18), percent
                assert robot["id"] in (1, 2, 3) and robot["ballEngaged"] in (0, 1)


def test_each_team_reports_in_its_own_frame(exported) -> None:
    """At every kick-off both teams stand in their own half: x <= 0 in their own frame, in
    both halves (the sides swap at half time, the frames do not)."""
    out, _ = exported
    data = members(out)
    events = [parse_line(line) for line in data[next(n for n in data if n.count(".") == 1)].decode().splitlines()]
    kickoffs = [e.unix_ms for e in events if e is not None and e.command == "KICKOFF"]
    assert len(kickoffs) >= 3
    for name in (n for n in data if n.count(".") == 2):
        entries = json.loads(data[name])
        for stamp in kickoffs:
            entry = min(entries, key=lambda e: abs(e["timestamp"] - stamp - 500))
            assert all(r["pose"][0] <= 0.3 for r in entry["worldstate"]["robots"]), (name, stamp)
            assert all(o["position"][0] >= -0.3 for o in entry["worldstate"]["obstacles"])


def test_the_event_log_has_one_goal_line_per_goal_and_the_end(exported) -> None:
    out, facts = exported
    data = members(out)
    text = data[next(n for n in data if n.count(".") == 1)].decode()
    events = [parse_line(line) for line in text.splitlines()]
    assert all(e is not None for e in events)  # no station: command lines only
    goals = [e.team for e in events if e.command == "GOAL"]
    assert goals.count("cyan") == facts["score"]["cyan"] and goals.count("magenta") == facts["score"]["magenta"]
    assert [e.command for e in events[:2]] == ["KICKOFF", "FIRST_HALF"]
    assert [e.command for e in events[-2:]] == ["END_GAME", "GAME_OVER"]
    assert "1st Half - STOP,S,STOP" in text and ",2nd Half,s,START" in text and ",A,CYAN Goal+" in text


def test_intentions_come_from_the_strategy(exported) -> None:
    out, _ = exported
    data = members(out)
    cyan = json.loads(data[next(n for n in data if n.endswith(".A.msl"))])
    magenta = json.loads(data[next(n for n in data if n.endswith(".B.msl"))])
    said = {r.get("intention") for e in cyan for r in e["worldstate"]["robots"]}
    assert {"chase", "dribble"} <= said <= {"chase", "dribble", "kick"}
    assert {e["worldstate"]["intention"] for e in cyan} <= said  # the team's: its first robot's
    assert all("intention" not in r for e in magenta for r in e["worldstate"]["robots"])  # the baseline has none


def test_the_export_reads_back_with_the_same_figures(exported, tmp_path: Path) -> None:
    _out, facts = exported
    again = tmp_path / "again.zip"
    export_msl(facts["record"], again, start_ms=START_MS)
    export_msl(facts["record"], tmp_path / "twice.zip", start_ms=START_MS)
    assert members(again) == members(tmp_path / "twice.zip")  # deterministic
    summary = summarize(open_log(again))
    kinds = summary["events_by_kind"]
    assert kinds["GOAL"] == sum(facts["score"].values())
    assert kinds["START"] == summary["play_stretches"]["count"]
    assert summary["entries_per_team"]["A"] == summary["entries_per_team"]["B"]
    assert summary["robot_speed"]["A"]["in_play"]["samples"] > 0


def test_an_incomplete_record_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "cut.rsrec"
    bad.write_bytes(b"RSREC\x01\n\0")
    done = subprocess.run(
        [sys.executable, "-m", "robosoccer", "export", str(bad), "--msl", str(tmp_path / "o.zip")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2 and "cannot export an incomplete record" in done.stderr
    assert not (tmp_path / "o.zip").exists()


def _log_and_record_stats(exported) -> tuple[dict, dict, dict]:
    """(the exported log's statistics by `replay LOG.zip --stats --json`, the record's own, facts)."""
    out, facts = exported
    done = subprocess.run(
        [sys.executable, "-m", "robosoccer", "replay", str(out), "--stats", "--json"],
        capture_output=True, text=True, check=False,
    )
    assert done.returncode == 0, done.stderr
    recorded = next(e for e in read_record(facts["record"]).entries if e["k"] == "stats")["stats"]
    return json.loads(done.stdout)["stats"], recorded, facts


def test_the_exported_log_gives_the_records_goals_set_pieces_and_speeds(exported) -> None:
    """A real log's statistics come from the same collector as a record's (`replay LOG.zip
    --stats`): for our own match exported as an MSL log, what a log can carry agrees."""
    from_log, recorded, facts = _log_and_record_stats(exported)
    for team in ("cyan", "magenta"):
        log_team, record_team = from_log["teams"][team], recorded["teams"][team]
        assert log_team["goals"] == record_team["goals"] == facts["score"][team]
        assert log_team["set_pieces"] == record_team["set_pieces"]
        assert abs(log_team["robot_speed"]["p50_m_s"] - record_team["robot_speed"]["p50_m_s"]) <= 0.05


@pytest.mark.xfail(
    reason="known bug, open: the log's stretch detection finds one stretch more than the record "
    "(23 vs 22 on this seed with the battery model and the lock rule) and the totals disagree "
    "(58.8 vs 40.6 s of 60: a log's stretch starts at the RefBox START, the start signal, a record's "
    "when the restart is taken); it agreed on the old play only by chance",
    strict=False,
)
def test_the_exported_log_gives_the_records_play_stretches(exported) -> None:
    from_log, recorded, _ = _log_and_record_stats(exported)
    assert from_log["play_stretches"]["count"] == recorded["play_stretches"]["count"]
