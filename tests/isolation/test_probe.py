"""A stranger's module body is loaded in a probe process, never in the simulator's (issue 13).

Resolving a spec runs its module's top level: a module that calls ``os._exit``, hangs or prints
as it loads must cost one clear line (exit 2, nothing written) or nothing at all — never the
simulator, the tournament or ``play``'s stdout. Real ``robosoccer`` subprocesses.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from robosoccer.isolation.probe import probe
from strategies import StrategyError

CLASS = '''
from robosoccer.command import Command


class Forward:
    def reset(self, info, rng):
        pass

    def decide(self, sense):
        return Command(1, 0.0, 100.0)
'''
BODIES = {
    "exits": ("import os\nos._exit(3)\n", "loading it ended its process (exit status 3)"),
    "hangs": ("while True:\n    pass\n", "loading it did not finish within 15 s"),
    "raises": ("raise RuntimeError('no')\n", "RuntimeError: no"),
}


def _module(folder: Path, name: str, body: str) -> Path:
    path = folder / f"{name}.py"
    path.write_text(body + CLASS)
    return path


def _play(folder: Path, spec: str, *flags: str, start: str = "60") -> subprocess.CompletedProcess[str]:
    argv = [sys.executable, "-m", "robosoccer", "play", "1v1", "--transport", "local", "--duration", "0.5",
            "--cyan", spec, "--start-budget", start, *flags]
    return subprocess.run(argv, capture_output=True, text=True, cwd=folder, timeout=120, stdin=subprocess.DEVNULL)


@pytest.mark.parametrize("kind", list(BODIES))
def test_a_module_that_fails_as_it_loads_is_one_line_and_exit_2(kind: str, tmp_path: Path) -> None:
    body, said = BODIES[kind]
    path = _module(tmp_path, kind, body)
    done = _play(tmp_path, f"{path}:Forward", start="1")  # the probe takes at least 15 s
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and said in lines[0], done.stderr
    assert done.stdout == "" and not (tmp_path / "records").exists()


def test_what_a_module_prints_as_it_loads_never_reaches_stdout(tmp_path: Path) -> None:
    path = _module(tmp_path, "chatty", "print('hello at import')\n")
    done = _play(tmp_path, f"{path}:Forward", "--json", "--quiet")
    assert done.returncode == 0, done.stderr
    assert len(done.stdout.splitlines()) == 1 and json.loads(done.stdout)["sim_seconds"] == 0.5
    assert "hello at import" not in done.stdout


def test_the_probe_says_what_is_wrong_with_a_spec(tmp_path: Path) -> None:
    path = _module(tmp_path, "good", "")
    probe(f"{path}:Forward", 1024, 5.0)
    with pytest.raises(StrategyError, match="has no Backward"):
        probe(f"{path}:Backward", 1024, 5.0)


def test_a_tournament_entrant_that_exits_as_it_loads_is_one_line(tmp_path: Path) -> None:
    path = _module(tmp_path, "exits", BODIES["exits"][0])
    cup = tmp_path / "cup.toml"
    cup.write_text(f'match = "1v1"\nseeds = 1\nduration = 1\nentrants = ["idle", "{path}:Forward"]\n')
    done = subprocess.run([sys.executable, "-m", "robosoccer", "tournament", str(cup), "--quiet"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120, stdin=subprocess.DEVNULL)
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "entrants[1]" in lines[0] and "exit status 3" in lines[0], done.stderr
