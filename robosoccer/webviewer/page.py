"""`write_html`: one self-contained HTML page that plays a match in the browser.

The page is `viewer.html` with `viewer.css` and `viewer.js` inlined and the match embedded as
JSON in ``<script type="application/json" id="match-data">``: no network, no CDN, it opens from
disk (``file://``). Elements with stable ids for tests and users: ``#canvas``, ``#play``,
``#speed``, ``#timeline``, ``#clock``, ``#score``, ``#mode``, ``#call``, ``#events`` (one ``li``
per event; a click jumps to its time), ``#detail`` (the robot clicked on the canvas), ``#stats``
(the match statistics of `robosoccer.stats`, one ``tr`` per statistic with a ``td`` per team,
then the match's figures; a hint when the page has none). The page
exposes a read-only hook ``window.robosoccerViewer`` with ``time()`` (match time shown, s),
``playing()``, ``frameCount()``, ``frame()`` (index shown) and ``selected()`` (the robot shown in
``#detail`` as ``"cyan 2"``, or null).

Payload (``format`` ``robosoccer-viewer/1``), compact integers: lengths in mm, angles in mrad,
times in ms. ``frames`` is columnar: ``t``, ``clock`` (ms), ``ball`` ([x, y] mm), ``score``,
``half``, ``mode`` and ``call`` (indices into ``strings``) and ``robots``: per frame one entry
per ``roster`` robot (null if absent), ``[x, y, angle, state, has_ball, command state, heading
(deg, 0.1), speed (rpm, 0.1), handler, kick (0.01), wheel A, B, C (rpm, 0.1)]``. ``stats`` is
the `robosoccer.stats` result (or null), floats to 0.001 like the events'. Non-finite numbers
become null. Geometry comes along in the same units: the pitch's fields and the robot's
footprint (convex pieces, outline loops and facing marker of
`robosoccer.render.glyph.RobotGlyph`), so the page draws what the `Renderer` draws.
"""

from __future__ import annotations

import dataclasses
import html
import json
import math
import re
from collections.abc import Mapping, Sequence
from importlib import resources
from pathlib import Path
from typing import Any

from robosoccer.pitch import PitchSpec
from robosoccer.render import palette
from robosoccer.render.glyph import RobotGlyph
from robosoccer.render.overlay import format_clock
from robosoccer.robot.shape import chassis_outline
from robosoccer.robot.spec import RobotSpec
from robosoccer.view import RobotFrame, WorldView

FORMAT = "robosoccer-viewer/1"
_MARKERS = ("@@TITLE@@", "@@STYLE@@", "@@SCRIPT@@", "@@DATA@@")


def _round(value: float, scale: float) -> int | None:
    """``value × scale`` rounded to an integer; None if not finite."""
    v = float(value) * scale
    return round(v) if math.isfinite(v) else None


def _fixed(value: float, digits: int) -> float | int | None:
    """``value`` rounded to ``digits`` decimals (an int when whole); None if not finite."""
    v = float(value)
    if not math.isfinite(v):
        return None
    r = round(v, digits)
    return int(r) if r == int(r) else r


def _mm(value: float) -> int | None:
    return _round(value, 1000.0)


def _robot_row(robot: RobotFrame) -> list[Any]:
    cmd = robot.command
    return [
        _mm(robot.x), _mm(robot.y), _round(robot.angle, 1000.0), int(robot.state), int(bool(robot.has_ball)),
        _fixed(cmd[0], 0), _fixed(cmd[1], 1), _fixed(cmd[2], 1), _fixed(cmd[3], 0), _fixed(cmd[4], 2),
        *(_fixed(w, 1) for w in robot.wheel_rpm),
        None if robot.battery_level is None else _fixed(robot.battery_level, 1),
    ]


def _plain(value: Any) -> Any:
    """A JSON-ready copy of an event value: floats to 0.001, non-finite to None, else str()."""
    if value is None or isinstance(value, bool | int | str):
        return value
    if isinstance(value, float):
        return _fixed(value, 3)
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _plain(dataclasses.asdict(value))
    return str(value)


def build_payload(
    views: Sequence[WorldView],
    events: Sequence[Mapping[str, Any]],
    pitch: PitchSpec,
    robot: RobotSpec,
    *,
    title: str = "robosoccer match",
    ball_radius: float = 0.11,
    stats: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """The JSON document the page plays (see the module docstring for its layout)."""
    if not views:
        raise ValueError("the web viewer needs at least one view")
    strings: list[str] = []
    index: dict[str, int] = {}

    def intern(s: str) -> int:
        if s not in index:
            index[s] = len(strings)
            strings.append(s)
        return index[s]

    roster: list[tuple[str, int]] = []
    slot: dict[tuple[str, int], int] = {}
    for view in views:
        for r in view.robots:
            key = (r.team, r.number)
            if key not in slot:
                slot[key] = len(roster)
                roster.append(key)

    frames: dict[str, list[Any]] = {k: [] for k in ("t", "clock", "ball", "score", "half", "mode", "call", "robots")}
    for view in views:
        frames["t"].append(_round(view.t, 1000.0))
        frames["clock"].append(_round(view.clock, 1000.0))
        frames["ball"].append([_mm(view.ball_x), _mm(view.ball_y)])
        frames["score"].append([int(view.score[0]), int(view.score[1])])
        frames["half"].append(int(view.half))
        frames["mode"].append(intern(str(view.mode)))
        frames["call"].append(intern(str(view.last_call)))
        rows: list[Any] = [None] * len(roster)
        for r in view.robots:
            rows[slot[(r.team, r.number)]] = _robot_row(r)
        frames["robots"].append(rows)

    glyph = RobotGlyph.from_outline(chassis_outline(robot))

    def shape(points: Any) -> list[list[int | None]]:
        return [[_mm(x), _mm(y)] for x, y in points]

    geometry = {f.name: _mm(getattr(pitch, f.name)) for f in dataclasses.fields(pitch)}
    return {
        "format": FORMAT,
        "title": title,
        "pitch": geometry,
        "robot": {
            "pieces": [shape(p) for p in glyph.pieces],
            "loops": [shape(lp) for lp in glyph.loops],
            "marker": shape(glyph.marker),
            "extent": _mm(glyph.extent),
            "label_offset": _mm(glyph.label_offset),
        },
        "ball_radius": _mm(ball_radius),
        "colours": {
            name.lower(): palette.hex_colour(getattr(palette, name))
            for name in ("CYAN", "MAGENTA", "BALL", "PITCH", "BORDER", "OUTSIDE", "WALL", "LINE",
                         "GOAL_FLOOR", "NET", "POST", "INK", "HAS_BALL", "LABEL", "UNKNOWN_TEAM")
        },
        "roster": [[team, number] for team, number in roster],
        "strings": strings,
        "frames": frames,
        "events": [_plain(dict(e)) for e in events],
        "stats": None if stats is None else _plain(dict(stats)),
    }


def _asset(name: str) -> str:
    return resources.files("robosoccer.webviewer").joinpath(name).read_text(encoding="utf-8")


def _script_json(payload: Mapping[str, Any]) -> str:
    """Compact JSON safe inside a ``<script>`` element (``<``, ``>``, ``&`` escaped)."""
    text = json.dumps(payload, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def render_html(
    views: Sequence[WorldView],
    events: Sequence[Mapping[str, Any]],
    pitch: PitchSpec,
    robot: RobotSpec,
    *,
    title: str = "robosoccer match",
    ball_radius: float = 0.11,
    stats: Mapping[str, Any] | None = None,
) -> str:
    """The page as a string (what `write_html` writes)."""
    payload = build_payload(views, events, pitch, robot, title=title, ball_radius=ball_radius, stats=stats)
    page = _asset("viewer.html")
    for marker in _MARKERS:
        if page.count(marker) != 1:
            raise RuntimeError(f"viewer.html must contain {marker} exactly once")
    script = _asset("stats_panel.js") + "\n" + _asset("viewer.js")
    style = _asset("viewer.css")
    if "</script" in script.lower() or "</style" in style.lower():
        raise RuntimeError("viewer.js / viewer.css must not contain a closing tag")
    last = views[-1]
    summary = f"{title} — {last.score[0]}:{last.score[1]} at {format_clock(last.clock)}"
    parts = {
        "TITLE": html.escape(summary),
        "STYLE": style,
        "DATA": _script_json(payload),
        "SCRIPT": script,
    }
    # One pass, so text inside one part (a title, say) can never be taken for another marker.
    return re.sub("@@(TITLE|STYLE|SCRIPT|DATA)@@", lambda m: parts[m.group(1)], page)


def write_html(  # noqa: PLR0917 - the positional order (views, events, path, pitch, robot, title) is the agreed API
    views: Sequence[WorldView],
    events: Sequence[Mapping[str, Any]],
    path: str | Path,
    pitch: PitchSpec,
    robot: RobotSpec,
    title: str = "robosoccer match",
    *,
    ball_radius: float = 0.11,
    stats: Mapping[str, Any] | None = None,
) -> Path:
    """Write the match viewer for ``views`` (in time order) and referee ``events`` at ``path``.

    Each event is a mapping with at least ``t`` (match time, s, the `WorldView.t` axis) and
    ``kind``; ``team`` and anything else (``robot``, ``x``, ``y``, ``detail``, as in
    `robosoccer.game.Event.to_dict`) is shown in the list. Returns the path. Raises ValueError
    for no views. ``stats`` (a `robosoccer.stats` result) fills the statistics panel.
    """
    target = Path(path)
    page = render_html(views, events, pitch, robot, title=title, ball_radius=ball_radius, stats=stats)
    target.write_text(page, encoding="utf-8")
    return target
