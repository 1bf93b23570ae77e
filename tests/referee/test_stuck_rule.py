"""`StuckRule`: the ball moving less than 0.5 m for 15 s in play, or locked between two robots
for 5 s → dropped ball."""

from __future__ import annotations

from referee_testkit import BODIES, PLAY, snap

from referee.stuck import StuckRule
from robosoccer.game import MatchRules, Team
from robosoccer.pitch import PITCHES

PITCH = PITCHES["msl"]
RULES = MatchRules()


def feed(rule: StuckRule, path, rules: MatchRules = RULES, dt: float = 0.1) -> list[tuple[float, str]]:  # type: ignore[no-untyped-def]
    events = []
    for k, ball in enumerate(path):
        events += [(round(e.t, 6), str(e.kind)) for e in rule.check(PLAY, snap(k * dt, ball), PITCH, rules, BODIES)]
    return events


def test_stuck_after_15_s_of_jiggling() -> None:
    # the ball wobbles by 0.2 m (< 0.5 m) for 20 s
    path = [(1.0 + 0.2 * (k % 2), 2.0) for k in range(201)]
    assert feed(StuckRule(), path) == [(15.0, "stuck")]


def test_not_stuck_while_the_ball_makes_progress() -> None:
    # 0.04 m per tick: 0.5 m every 1.3 s
    path = [(-8.0 + 0.04 * k, 0.0) for k in range(201)]
    assert feed(StuckRule(), path) == []


def test_slow_creep_is_stuck() -> None:
    # 0.45 m in 15 s
    path = [(0.003 * k, 0.0) for k in range(151)]
    assert feed(StuckRule(), path) == [(15.0, "stuck")]


def test_event_at_the_ball() -> None:
    rule = StuckRule()
    rule.check(PLAY, snap(0.0, (3.0, -4.0)), PITCH, RULES, BODIES)
    (event,) = rule.check(PLAY, snap(15.0, (3.1, -4.0)), PITCH, RULES, BODIES)
    assert (event.x, event.y, event.team) == (3.1, -4.0, None)


def test_reset_forgets() -> None:
    rule = StuckRule()
    rule.check(PLAY, snap(0.0, (1.0, 1.0)), PITCH, RULES, BODIES)
    rule.reset()
    assert rule.check(PLAY, snap(15.0, (1.0, 1.0)), PITCH, RULES, BODIES) == []


def locked_feed(rule: StuckRule, contacts, dt: float = 0.1) -> list[tuple[float, str, str]]:  # type: ignore[no-untyped-def]
    """Feed ticks whose ``touching`` is each entry of ``contacts``; the ball creeps 0.1 m a tick
    (progress, so the distance test alone never fires)."""
    events = []
    for k, touching in enumerate(contacts):
        tick = snap(k * dt, (-8.0 + 0.1 * k, 0.0), touching=touching)
        events += [(round(e.t, 6), str(e.kind), e.detail) for e in rule.check(PLAY, tick, PITCH, RULES, BODIES)]
    return events


BOTH = [(Team.CYAN, 1), (Team.MAGENTA, 2)]


def test_a_ball_locked_between_the_teams_for_5_s_is_stuck() -> None:
    assert locked_feed(StuckRule(), [BOTH] * 80) == [(5.0, "stuck", "locked")]


def test_short_breaks_do_not_end_a_lock_but_a_longer_one_does() -> None:
    # 0.3 s breaks every 2 s: still one lock, called at 5 s of the first contact
    flicker = ([BOTH] * 17 + [[(Team.CYAN, 1)]] * 3) * 5
    assert locked_feed(StuckRule(), flicker) == [(5.0, "stuck", "locked")]
    # a 0.7 s break (> LOCK_GAP) every 3 s starts the count again: never 5 s
    broken = ([BOTH] * 23 + [[(Team.CYAN, 1)]] * 7) * 4
    assert locked_feed(StuckRule(), broken) == []


def test_two_team_mates_lock_it_too_but_one_robot_alone_does_not() -> None:
    assert locked_feed(StuckRule(), [[(Team.MAGENTA, 1), (Team.MAGENTA, 2)]] * 80) == [(5.0, "stuck", "locked")]
    assert locked_feed(StuckRule(), [[(Team.CYAN, 1)]] * 80) == []
