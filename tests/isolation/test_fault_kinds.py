"""Every fault of a strategy costs only its own robot, in every transport (issue 13, point 1).

Each fault kind is one robot's strategy (tests/isolation/faulty.py, loaded by path), so one
match covers many kinds: 6v6 with a different fault on each of eleven robots (and one good
robot), and 2v2 with the wall-clock kinds (cyan hangs in ``__init__``, magenta's robots sleep
and spin in ``decide``). Each match is a real ``robosoccer play ... --json`` subprocess in each
transport (``--transport local``, the default zenoh with controllers in the simulator process,
``--spawn``). For every kind and transport: exit 0, the whole ``--duration`` played, a complete
record that ``replay --verify`` re-simulates, exactly one ``strategy_fault`` event of the
expected kind for that robot, the robot in state 0 from its fault on while the good robots play
on, stdout exactly one JSON line (the strategies print), and — for the deterministic kinds —
the same record byte for byte in the three transports.
"""

from __future__ import annotations

import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from robosoccer.record import read_record
from robosoccer.verification import verify

HERE = Path(__file__).resolve().parent
DURATION = 3.0
TRANSPORTS = {"local": ["--transport", "local"], "zenoh": [], "spawn": ["--spawn"]}
START = ["--start-budget", "20", "--wait", "60"]
"""The workers' start budget, s, and how long ``play`` waits for spawned controllers to join:
these are the suite's first worker processes, and on a 2-core machine fresh from its install
(numpy's files not yet in the page cache) a dozen of them importing at once took longer than the
5 s default. A spawned controller joins only after its worker's reset, so the wait must outlast
the start budget (HangReset and HangInit use all of it)."""
MATCHES = {
    # name: (match file, cyan, magenta, flags)
    "six": ("6v6.toml", "ByRobot", "ByRobot", ["--budget", "5", *START]),
    "timed": ("2v2.toml", "HangInit", "ByRobotTimed", ["--budget", "0.2", *START]),
}
KINDS: dict[str, tuple[str, str, int, str | None, int]] = {
    # strategy: (match, team, robot, expected fault kind, decision of the fault)
    "Raise": ("six", "cyan", 0, "strategy_error", 10),
    "Exit": ("six", "cyan", 1, "strategy_error", 10),
    "Interrupt": ("six", "cyan", 2, "strategy_error", 10),
    "Garbage": ("six", "cyan", 3, "invalid_command", 10),
    "ForgedNaN": ("six", "cyan", 4, "invalid_command", 10),
    "Forged99": ("six", "cyan", 5, "invalid_command", 10),
    "HangReset": ("six", "magenta", 0, "timeout", 0),
    "OsExit": ("six", "magenta", 1, "crash", 10),
    "Segfault": ("six", "magenta", 2, "crash", 10),
    "Memory": ("six", "magenta", 3, "memory", 10),
    "Printer": ("six", "magenta", 4, None, 10),
    "HangInit": ("timed", "cyan", 0, "timeout", 0),
    "Sleep": ("timed", "magenta", 0, "timeout", 10),
    "Spin": ("timed", "magenta", 1, "timeout", 10),
}


@dataclass(frozen=True, slots=True)
class Played:
    returncode: int
    stdout: str
    stderr: str
    record: Path


def _play(name: str, transport: str, folder: Path) -> Played:
    record = folder / f"{name}-{transport}.rsrec"
    match, cyan, magenta, flags = MATCHES[name]
    strategy = HERE / "faulty.py"
    argv = [
        sys.executable, "-m", "robosoccer", "play", str(HERE / match), "--duration", f"{DURATION:g}", "--json",
        "--quiet", "--cyan", f"{strategy}:{cyan}", "--magenta", f"{strategy}:{magenta}", "--record", str(record),
        *flags, *TRANSPORTS[transport],
    ]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=300, cwd=folder, stdin=subprocess.DEVNULL)
    return Played(done.returncode, done.stdout, done.stderr, record)


@pytest.fixture(scope="module")
def played(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, str], Played]:
    folder = tmp_path_factory.mktemp("isolation")
    cases = [(name, transport) for name in MATCHES for transport in TRANSPORTS]
    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(cases, pool.map(lambda case: _play(*case, folder), cases), strict=True))


def _summary(run: Played) -> dict[str, Any]:
    lines = run.stdout.splitlines()
    assert len(lines) == 1, f"stdout must be the summary alone, got {run.stdout[:500]!r} (stderr {run.stderr[-500:]!r})"
    summary: dict[str, Any] = json.loads(lines[0])
    return summary


@pytest.mark.parametrize("transport", list(TRANSPORTS))
@pytest.mark.parametrize("kind", list(KINDS))
def test_a_fault_costs_only_its_robot(played: dict[tuple[str, str], Played], kind: str, transport: str) -> None:
    name, team, number, expected, fault_at = KINDS[kind]
    run = played[(name, transport)]
    assert run.returncode == 0, run.stderr[-2000:]
    summary = _summary(run)
    assert summary["sim_seconds"] == DURATION
    record = read_record(run.record)
    assert record.is_complete and record.end is not None
    assert record.end["summary"]["sim_seconds"] == DURATION
    checked = verify(run.record)
    assert checked.ok, checked.message
    row = summary["counters"]["strategies"][team]
    assert row["isolated"] is True and Path(row["log"]).is_file()
    mine = [e for e in summary["events"] if e["kind"] == "strategy_fault" and (e["team"], e["robot"]) == (team, number)]
    robots = [(r["team"], r["number"]) for r in _robots(record)]
    index = robots.index((team, number))
    states = [entry["commands"][index][0] for entry in record.entries if entry["k"] == "tick"]
    if expected is None:
        assert mine == []
        assert any(state != 0.0 for state in states[fault_at:]), "a good robot plays on"
        return
    assert [e["detail"].split(":")[0] for e in mine] == [expected]
    assert row["faults"].get(expected, 0) > 0
    assert all(state == 0.0 for state in states[fault_at:]), "the robot idles from its fault on"


def _robots(record: Any) -> list[dict[str, Any]]:
    players = record.header["config"]["players"]
    return [{"team": team, "number": n} for team in ("cyan", "magenta") for n in range(players)]


def test_a_strategy_s_output_goes_to_its_log(played: dict[tuple[str, str], Played]) -> None:
    for transport in TRANSPORTS:
        run = played[("six", transport)]
        log = Path(_summary(run)["counters"]["strategies"]["magenta"]["log"]).read_text()
        assert "hello from the strategy" in log and "and on stderr" in log and "raw fd 1" in log, transport
        assert "hello from the strategy" not in run.stderr


def test_records_of_deterministic_faults_are_equal_across_transports(played: dict[tuple[str, str], Played]) -> None:
    local, *others = (played[("six", transport)].record.read_bytes() for transport in TRANSPORTS)
    for transport, other in zip(list(TRANSPORTS)[1:], others, strict=True):
        assert other == local, f"the {transport} record differs from the local one"
