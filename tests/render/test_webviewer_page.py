"""The web viewer's page as text: self-contained, its payload compact, exact and safe to embed."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import pytest
from render_scene import make_view, moving_views, robot, three_v_three

from robosoccer.pitch import PitchSpec
from robosoccer.robot.spec import RobotSpec
from robosoccer.webviewer import FORMAT, build_payload, render_html, write_html

EVENTS = [
    {"t": 0.3, "kind": "touch", "team": "cyan", "robot": 2, "x": 0.51234, "y": -2.0, "detail": ""},
    {"t": 2.0, "kind": "goal", "team": "magenta", "robot": 1, "x": 9.1, "y": 0.0, "detail": "own_goal"},
]


def embedded(page: str) -> dict[str, Any]:
    match = re.search(r'<script type="application/json" id="match-data">(.*?)</script>', page, re.S)
    assert match is not None
    data: dict[str, Any] = json.loads(match.group(1))
    return data


def test_page_is_self_contained(tmp_path: Path) -> None:
    path = write_html(moving_views(10), EVENTS, tmp_path / "m.html", PitchSpec(), RobotSpec(), "Match")
    page = path.read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"\b(src|href)\s*=\s*[\"'](?!data:)", page), "no external resources"
    assert "http://" not in page and "https://" not in page
    assert "@import" not in page and "fetch(" not in page and "XMLHttpRequest" not in page
    assert page.count("</script>") == 2  # the data and the code, nothing else
    for element_id in ("canvas", "play", "speed", "timeline", "clock", "score", "events", "detail"):
        assert f'id="{element_id}"' in page
    assert "window.robosoccerViewer" in page
    assert "@@" not in page


def test_payload_is_compact_integers_in_mm_mrad_ms() -> None:
    views = moving_views(3)
    data = build_payload(views, EVENTS, PitchSpec(), RobotSpec(), title="M")
    assert data["format"] == FORMAT
    frames = data["frames"]
    assert frames["t"] == [0, 100, 200]
    assert data["roster"] == [["cyan", 1], ["cyan", 2], ["cyan", 3], ["magenta", 1], ["magenta", 2], ["magenta", 3]]
    first = frames["robots"][0][0]
    r = views[0].robots[0]
    assert first[:5] == [round(r.x * 1000), round(r.y * 1000), round(r.angle * 1000), r.state, 0]
    assert first[5:] == [1, 30, 250, 0, 0, 121, -80.5, 33.2, None]  # battery unknown in this scene
    assert frames["ball"][0] == [-2000, 1000]
    assert data["strings"][frames["mode"][0]] == "play"
    assert data["pitch"]["length"] == 18000 and data["pitch"]["line_width"] == 125
    assert data["ball_radius"] == 110
    assert data["events"][0]["x"] == 0.512
    assert data["colours"]["cyan"] == "#00ffff" and data["colours"]["magenta"] == "#ff00ff"


def test_absent_robots_and_non_finite_numbers_become_null() -> None:
    lone = robot("cyan", 7, (math.nan, 1.0, math.inf))
    views = [make_view(t=0.0), make_view(t=0.1, robots=three_v_three([lone]), ball=(math.nan, 0.0))]
    data = build_payload(views, [{"t": math.nan, "kind": "stuck"}], PitchSpec(), RobotSpec())
    assert data["roster"][-1] == ["cyan", 7]
    assert data["frames"]["robots"][0][-1] is None
    assert data["frames"]["robots"][1][-1][:3] == [None, 1000, None]
    assert data["frames"]["ball"][1] == [None, 0]
    assert data["events"][0]["t"] is None
    json.dumps(data, allow_nan=False)


def test_hostile_strings_cannot_break_out_of_the_page() -> None:
    title = "</script><script>alert(1)</script> & @@SCRIPT@@"
    events = [{"t": 1.0, "kind": "goal", "team": "cyan", "detail": "</script><!--"}]
    page = render_html([make_view(last_call="</script>")], events, PitchSpec(), RobotSpec(), title=title)
    assert page.count("</script>") == 2
    assert "<title>&lt;/script&gt;" in page
    data = embedded(page)
    assert data["title"] == title
    assert data["events"][0]["detail"] == "</script><!--"


def test_size_of_600_frames_of_6_robots(tmp_path: Path) -> None:
    path = write_html(moving_views(600), EVENTS, tmp_path / "m.html", PitchSpec(), RobotSpec())
    assert path.stat().st_size < 400_000


def test_no_views_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="at least one view"):
        write_html([], [], tmp_path / "m.html", PitchSpec(), RobotSpec())
