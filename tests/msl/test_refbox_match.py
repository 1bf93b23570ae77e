"""``play --refbox``: two base stations follow a whole scripted match over the real protocol.

A real ``robosoccer play`` subprocess serves the RefBox 2.0 protocol; two stations written from
the protocol facts (station.py) connect, answer each command with a worldstate, and read until
``GAME_OVER``. The record is then verified and compared with the same match played without
stations: what the stations send must not change the match.
"""

from __future__ import annotations

import json
from pathlib import Path

from msl_helpers import SCRIPTED
from station import Station, worldstate

from robosoccer.match_config import load_match
from robosoccer.msl.server import DEFAULT_ADDRESSES
from robosoccer.play import run_match
from robosoccer.record import read_record
from robosoccer.replay import verify

CYAN, MAGENTA = DEFAULT_ADDRESSES
REFBOX_SEED = 1
"""Seed of the refbox match (`team` vs `chaser`): it ends 2-0, so GOAL and the kick-off after it
are announced. Chosen for having goals: the export's `SCRIPTED_SEED` (a talking chaser for cyan)
ends 0-0 with `team`, as do seeds 0 and 5, since the battery model and the lock rule."""


def test_two_stations_follow_the_scripted_match(play, tmp_path: Path) -> None:
    record = tmp_path / "refbox.rsrec"
    match = play(
        str(SCRIPTED),
        "--transport",
        "local",
        "--seed",
        str(REFBOX_SEED),
        "--record",
        str(record),
        "--json",
        "--wait",
        "60",
    )
    cyan = Station(match.port)
    assert cyan.receive() == {"command": "WELCOME", "targetTeam": CYAN}  # first to connect is cyan
    magenta = Station(match.port)
    assert magenta.receive() == {"command": "WELCOME", "targetTeam": MAGENTA}
    seen: dict[str, list[dict[str, object]]] = {"cyan": [], "magenta": []}
    while not seen["cyan"] or seen["cyan"][-1]["command"] != "GAME_OVER":  # in turn, answering each command
        for team, station in (("cyan", cyan), ("magenta", magenta)):
            seen[team].append(station.receive())
            station.send(worldstate())
    code, out, err = match.finish()
    assert code == 0, err
    score = json.loads(out)["score"]
    assert score["cyan"] + score["magenta"] >= 2, score  # the scripted match has goals to announce
    assert seen["cyan"] == seen["magenta"]  # every command goes to every station
    commands = seen["cyan"]
    names = [c["command"] for c in commands]
    assert names[:2] == ["KICKOFF", "FIRST_HALF"] and commands[0]["targetTeam"] == CYAN
    assert names[2] == "START"
    assert names[-2:] == ["END_GAME", "GAME_OVER"]
    assert names.count("HALF_TIME") == 1 and names.count("SECOND_HALF") == 1
    goals = [c["targetTeam"] for c in commands if c["command"] == "GOAL"]
    assert sorted(goals) == sorted([CYAN] * score["cyan"] + [MAGENTA] * score["magenta"])  # one GOAL per goal
    other = {CYAN: MAGENTA, MAGENTA: CYAN}
    for index, name in enumerate(names):  # every goal: STOP, GOAL, then the other team's kick-off
        if name == "GOAL":
            scorer = commands[index]["targetTeam"]
            assert names[index - 1] == "STOP"
            assert commands[index + 1] == {"command": "KICKOFF", "targetTeam": other[scorer]}
    both = {c["command"] for c in commands if c["targetTeam"] == ""}
    assert both >= {"START", "STOP", "FIRST_HALF", "HALF_TIME", "SECOND_HALF", "END_GAME", "GAME_OVER"}
    assert all(c["targetTeam"] in (CYAN, MAGENTA) for c in commands if c["command"] in ("KICKOFF", "GOAL", "THROWIN"))

    outcome = verify(record)
    assert outcome.ok, outcome.message
    entries = read_record(record).entries
    sent = [e for e in entries if e["k"] == "msl_worldstate"]
    assert {e["team"] for e in sent} == {"cyan", "magenta"}
    assert sent[0]["worldstate"] == worldstate()  # stored as sent
    notes = [(e["note"], e["team"]) for e in entries if e["k"] == "refbox"]
    assert notes[:2] == [("connected", "cyan"), ("connected", "magenta")]

    # the same match without stations: the same commands, states and events, entry for entry
    plain = tmp_path / "plain.rsrec"
    run_match(load_match(str(SCRIPTED)), REFBOX_SEED, record=plain)
    strip = [e for e in entries if e["k"] not in ("msl_worldstate", "refbox")]
    assert strip == list(read_record(plain).entries)


def test_the_match_plays_on_when_no_station_comes(tmp_path: Path) -> None:
    from robosoccer.msl.server import RefboxConfig

    record = tmp_path / "alone.rsrec"
    result = run_match(load_match(str(SCRIPTED)), 0, duration=1.0, record=record, refbox=RefboxConfig(port=0, wait=0.2))
    assert result.counters["refbox"]["connections"] == 0
    notes = [e for e in read_record(record).entries if e["k"] == "refbox"]
    assert [(n["note"], n["decision"]) for n in notes] == [("wait_timeout", 0)]
    assert "cyan, magenta" in notes[0]["detail"]
    assert verify(record).ok


def test_a_busy_port_is_one_line_and_exit_2(tmp_path: Path) -> None:
    import socket
    import subprocess
    import sys

    with socket.create_server(("127.0.0.1", 0)) as busy:
        port = busy.getsockname()[1]
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "robosoccer",
                "play",
                str(SCRIPTED),
                "--transport",
                "local",
                "--duration",
                "1",
                "--refbox",
                f"127.0.0.1:{port}",
                "--record",
                str(tmp_path / "x.rsrec"),
                "--quiet",
            ],
            capture_output=True,
            text=True,
            check=False,
        )
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and f"--refbox 127.0.0.1:{port}: cannot listen" in done.stderr
    assert not (tmp_path / "x.rsrec").exists()


def test_bad_refbox_endpoint_is_exit_2() -> None:
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "robosoccer", "play", str(SCRIPTED), "--refbox", "host:99999", "--quiet"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2
    assert "PORT 0 to 65535" in done.stderr and done.stderr.count("\n") == 1


def test_realtime_with_a_station(play, tmp_path: Path) -> None:
    """--realtime: the match runs on the wall clock; a station gets the start and sends at its pace."""
    record = tmp_path / "realtime.rsrec"
    match = play(
        str(SCRIPTED), "--transport", "local", "--realtime", "--duration", "3", "--record", str(record), "--wait", "2"
    )
    station = Station(match.port)
    assert station.receive()["command"] == "WELCOME"
    first = [station.receive()["command"] for _ in range(3)]
    assert first == ["KICKOFF", "FIRST_HALF", "START"]
    station.send(worldstate(team="LIVE"))
    code, _, err = match.finish()
    assert code == 0, err
    entries = read_record(record).entries
    notes = [e["note"] for e in entries if e["k"] == "refbox"]
    assert notes[0] == "connected" and "wait_timeout" in notes  # magenta never came
    assert [e["worldstate"]["teamName"] for e in entries if e["k"] == "msl_worldstate"] == ["LIVE"]
    assert verify(record).ok
