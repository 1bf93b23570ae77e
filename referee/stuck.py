"""`StuckRule`: no progress in the game → dropped ball (MSL: the referee drops the ball when
the game is stuck; the ssl-game-controller's ``process_noprogress.go`` does the same).

In PLAY, the rule keeps an anchor (ball position and time). Whenever the ball is
``stuck_distance`` or more from the anchor, the anchor moves to the ball. When the anchor is
``stuck_time`` old, the game is stuck: ``stuck`` at the ball's position. A robot that holds the
ball still is stuck too; one that dribbles it is making progress.

The game is also stuck when the ball is **locked** between robots: two or more robots in
contact with it (`referee.touch.touching`: touching or holding it) for ``lock_time`` of play,
breaks of at most `LOCK_GAP` not counting as an end. Two handlers gripping the one ball from
either side can carry it slowly enough to beat neither the distance test above nor the pushing
rule (each robot keeps under ``pushing_speed``) for a whole half; two team-mates driving into the
ball from either side (the `chaser` baseline's robots all chase it) can roll it along for as
long. A referee whistles either tussle dead. The event is the same ``stuck`` (detail
``"locked"``), so it is handled, logged and restarted (a dropped ball at the ball) like any other
stuck game.
"""

from __future__ import annotations

import math

from referee.touch import touching
from robosoccer.game import Bodies, Event, EventKind, GameState, MatchRules, PlayMode, Snapshot
from robosoccer.pitch import PitchSpec

LOCK_GAP = 0.5
"""Longest break in the teams' contact with the ball that still continues a lock, s: the ball
bounces between two locked handlers and each loses it for a few ticks."""


class StuckRule:
    """Emits ``stuck`` when the ball has stayed within ``stuck_distance`` for ``stuck_time``."""

    modes = frozenset({PlayMode.PLAY})

    def __init__(self) -> None:
        self._anchor: tuple[float, float, float] | None = None
        self._locked_since: float | None = None
        self._locked_last = 0.0

    def reset(self) -> None:
        self._anchor = None
        self._locked_since = None

    def check(
        self, state: GameState, snap: Snapshot, pitch: PitchSpec, rules: MatchRules, bodies: Bodies
    ) -> list[Event]:
        x, y, t = snap.ball_x, snap.ball_y, snap.t
        if self._locked(snap, t) >= rules.lock_time:
            self._anchor = (x, y, t)
            self._locked_since = None
            return [Event(t, EventKind.STUCK, None, None, x, y, "locked")]
        anchor = self._anchor
        if anchor is None or math.hypot(x - anchor[0], y - anchor[1]) >= rules.stuck_distance:
            self._anchor = (x, y, t)
            return []
        if t - anchor[2] >= rules.stuck_time:
            self._anchor = (x, y, t)
            return [Event(t, EventKind.STUCK, None, None, x, y)]
        return []

    def _locked(self, snap: Snapshot, t: float) -> float:
        """How long the ball has been locked between robots at ``t``, s (0: it is not)."""
        if len(touching(snap)) >= 2:
            if self._locked_since is None or t - self._locked_last > LOCK_GAP:
                self._locked_since = t
            self._locked_last = t
            return t - self._locked_since
        if self._locked_since is not None and t - self._locked_last > LOCK_GAP:
            self._locked_since = None
        return 0.0
