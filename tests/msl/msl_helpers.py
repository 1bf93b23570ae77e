"""Helpers of the MSL tests: the scripted match file, a ``play --refbox`` subprocess and
the real 2016 excerpt (read from the shared test data beside the checkout)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).parent
SCRIPTED = HERE / "data" / "scripted.toml"
"""Two 30 s halves of 3v3; seed 3 scores 2–1 in a few wall seconds (team vs chaser)."""
SCRIPTED_SEED = 3


def excerpt_path() -> Path | None:
    """The RoboCup 2016 excerpt ``shared/msl/test_log2.zip`` next to (a parent of) this checkout."""
    for parent in HERE.resolve().parents:
        candidate = parent / "shared" / "msl" / "test_log2.zip"
        if candidate.is_file():
            return candidate
    return None


class Play:
    """``robosoccer play … --refbox 127.0.0.1:0`` in a subprocess; ``port`` read from its stderr."""

    def __init__(self, *args: str) -> None:
        command = [sys.executable, "-m", "robosoccer", "play", *args, "--refbox", "127.0.0.1:0", "--quiet"]
        self.process = subprocess.Popen(
            command,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env={**os.environ, "PYTHONUNBUFFERED": "1"},
        )
        self.stderr: list[str] = []
        assert self.process.stderr is not None
        for line in self.process.stderr:
            self.stderr.append(line)
            if "RefBox listening on" in line:
                self.port = int(line.rsplit(":", 1)[1])
                break
        else:
            raise AssertionError(f"play never listened: {''.join(self.stderr)}")

    def finish(self, timeout: float = 300.0) -> tuple[int, str, str]:
        out, err = self.process.communicate(timeout=timeout)
        return self.process.returncode, out, "".join(self.stderr) + err


def write_long_log(path: Path, minutes: float, *, hz: float = 9.0, robots: int = 5) -> int:
    """Write a synthetic MSL log zip of ``minutes`` (both teams at ``hz``, robots circling in a
    "y"-axis frame at 1–2 m/s, a START/STOP cycle every 20 s with a throw-in between); returns
    the bytes of JSON written. Streamed into the zip, so writing it costs no memory either."""
    import json
    import math
    import zipfile

    start = 1_467_553_840_000
    count = int(minutes * 60 * hz)
    written = 0
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for letter, name in (("A", "TUE"), ("B", "WTR")):
            with archive.open(f"20160703_155014.{letter}.msl", "w") as member:
                member.write(b"[\n")
                for k in range(count):
                    t = k / hz
                    bots = []
                    for r in range(robots):
                        w = (1.0 + 0.2 * r) / 3.0
                        phase = w * t + r
                        bots.append(
                            {
                                "id": r + 1,
                                "pose": [
                                    round(3 * math.cos(phase), 3),
                                    round(3 * math.sin(phase) - 2, 3),
                                    round(phase, 3),
                                ],
                                "targetPose": [0.0, 0.0, 0.0],
                                "velocity": [round(-3 * w * math.sin(phase), 3), round(3 * w * math.cos(phase), 3), w],
                                "intention": "circle",
                                "batteryLevel": 90.0,
                                "ballEngaged": 0,
                            }
                        )
                    entry = {
                        "teamName": name,
                        "timestamp": start + round(1000 * t),
                        "gametimeMs": round(1000 * t),
                        "worldstate": {
                            "type": "worldstate",
                            "teamName": name,
                            "intention": "play",
                            "robots": bots,
                            "balls": [
                                {"position": [0.0, round(t % 10 - 5, 3), 0.0], "velocity": [0, 1, 0], "confidence": 1.0}
                            ],
                            "obstacles": [
                                {"position": [1.0, 2.0], "velocity": [0.0, 0.0], "radius": 0.25, "confidence": 0.9}
                            ],
                            "ageMs": 40,
                        },
                    }
                    data = (b",\n" if k else b"") + json.dumps(entry).encode()
                    member.write(data)
                    written += len(data)
                member.write(b"\n]\n")
        lines = [f"{start},00:00(00:00),Pre-Game,K,CYAN Kickoff", f"{start},00:00(00:00),1st Half,1,1st half"]
        for cycle in range(int(minutes * 3)):
            t = start + cycle * 20000
            clock = f"{(cycle * 15) // 60 % 60:02d}:{(cycle * 15) % 60:02d}"
            lines += [
                f"{t + 1000},00:01({clock}),1st Half,s,START",
                f"{t + 16000},00:16({clock}),1st Half - STOP,S,STOP",
                f"{t + 18000},00:18({clock}),1st Half - STOP,T,CYAN Throw In",
            ]
        archive.writestr("20160703_155014.msl", "\n".join(lines) + "\n")
    return written
