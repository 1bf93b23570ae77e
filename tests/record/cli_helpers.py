"""Running ``robosoccer`` as a user would — a real subprocess — for the record-safety tests."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

from robosoccer.record import read_record

PLAY_QUICK = ("play", "1v1", "--transport", "local", "--quiet")
"""A short in-process match: the fastest ``play`` there is (add ``--duration``)."""
PLAY_LONG = ("play", "5v5", "--quiet")
"""A match that lasts long enough to be interrupted mid-way (a full 5v5: 2,000 simulated s, over
ten wall seconds even in process; a full 1v1 can end between two looks at its record on a busy
machine). Add ``--transport``."""


def robosoccer(*args: str, cwd: Path, timeout: float = 120, **kwargs: Any) -> subprocess.CompletedProcess[str]:
    """Run ``python -m robosoccer.cli ARGS`` in ``cwd`` to completion."""
    return subprocess.run(
        [sys.executable, "-m", "robosoccer.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
        check=False,
        **kwargs,
    )


if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    # A shell that starts the suite in the background (``.ci/run &``) ignores SIGINT; a child
    # inherits an ignored signal through exec, and Python then installs no Ctrl-C handler, so the
    # Ctrl-C tests would send a signal nobody hears. Handled here, it is back at its default in
    # every child.
    signal.signal(signal.SIGINT, signal.default_int_handler)


def start(*args: str, cwd: Path, **kwargs: Any) -> subprocess.Popen[str]:
    """Start ``python -m robosoccer.cli ARGS`` in ``cwd`` (stdout and stderr piped)."""
    return subprocess.Popen(
        [sys.executable, "-m", "robosoccer.cli", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=cwd,
        **kwargs,
    )


def wait_for_states(proc: subprocess.Popen[str], path: Path, states: int, timeout: float = 120) -> None:
    """Return once the record being written at ``path`` holds ``states`` whole state entries.

    Polls the file, pausing in ``proc.wait`` between looks (so a child that dies ends the wait);
    the condition, not a fixed delay, decides when the test goes on.
    """
    waited = 0.0
    while waited < timeout:
        if path.exists() and path.stat().st_size > 0:
            record = read_record(path)
            if sum(1 for e in record.entries if e["k"] == "state") >= states:
                return
        try:
            proc.wait(timeout=0.02)
        except subprocess.TimeoutExpired:
            waited += 0.02
            continue
        _, err = proc.communicate()
        raise AssertionError(f"the match ended (rc {proc.returncode}) before {path} had {states} states: {err}")
    proc.kill()
    raise AssertionError(f"{path} did not reach {states} states in {timeout} s")


def one_line(text: str) -> str:
    """The single line of ``text`` (assert there is exactly one, and no traceback)."""
    lines = [line for line in text.splitlines() if line.strip()]
    assert len(lines) == 1, text
    assert "Traceback" not in text, text
    return lines[0]


def snapshot(folder: Path) -> dict[str, bytes | str]:
    """Every entry under ``folder``: a file's bytes, or what else it is."""
    out: dict[str, bytes | str] = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs:
            out[os.path.relpath(os.path.join(root, name), folder)] = "dir"
        for name in files:
            path = Path(root, name)
            out[os.path.relpath(path, folder)] = path.read_bytes() if path.is_file() else "special"
    return out
