"""`MatchRules`: the referee's numbers, and `EventHandling`: what it does with each judgement.

The event handling follows the ssl-game-controller's per-event behaviour: each kind of judgement
a rule can emit is *accepted* (it moves the game: a stoppage, a free kick), *logged* (kept in the
referee's log, the game goes on) or *ignored*. In a match file::

    [rules.events]
    pushing = "log"
    stuck = "ignore"

The kinds of the game's own flow (touch, restart_signal, kick_off_taken, restart_taken,
half_time, half_started, full_time) are always accepted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from enum import StrEnum

from robosoccer.config import DAY_S, Range, require
from robosoccer.game.bodies import Bodies


class Verdict(StrEnum):
    """What the referee does with an event of a given kind."""

    ACCEPT = "accept"
    """Apply it: the game state moves (`referee.state_machine.advance`)."""
    LOG = "log"
    """Keep it in the referee's log; the game state does not move."""
    IGNORE = "ignore"
    """Drop it."""


@dataclass(frozen=True, slots=True)
class EventHandling:
    """The `Verdict` (``"accept"``, ``"log"`` or ``"ignore"``) for each kind of judgement.

    Field names are the `EventKind` values they govern. ``ignore`` replaces the old
    ``*_enabled = false`` toggles of `MatchRules`.

    A ``goal_disallowed`` is judged by its reason instead of its kind (`Event.judgement`): each
    goal-validity rule has its own field, named after its reason
    (`robosoccer.game.GOAL_DISALLOWED_REASONS`).
    """

    goal: str = Verdict.ACCEPT
    ball_out: str = Verdict.ACCEPT
    stuck: str = Verdict.ACCEPT
    restart_timeout: str = Verdict.ACCEPT
    """MSL 7 s rule: a restart not taken in time is in play anyway."""
    dribble_too_far: str = Verdict.ACCEPT
    backward_dribble: str = Verdict.ACCEPT
    illegal_defence: str = Verdict.ACCEPT
    illegal_attack: str = Verdict.ACCEPT
    pushing: str = Verdict.ACCEPT
    double_touch: str = Verdict.ACCEPT
    """MSL: a restart's kicker touches the ball again before another robot has (`referee.double_touch`)."""
    kick_off_not_passed: str = Verdict.ACCEPT
    """MSL RC-8.3: a goal after a kick-off counts only once a team-mate of the kick-off taker has
    touched the ball (a ``goal_disallowed`` reason, `referee.kick_off_pass`)."""
    shot_from_own_half: str = Verdict.ACCEPT
    """MSL RC-10.1.1: the scoring kick must be taken in the opponent half (`referee.own_half_shot`)."""
    no_pass_after_regain: str = Verdict.ACCEPT
    """MSL RC-10.1.2: after regaining the ball in its own half a team scores only once a team-mate
    received it in the opponent half after a free roll (`referee.regain_pass`)."""
    dribbled_goal: str = Verdict.IGNORE
    """KRSBI-Beroda: a goal dribbled into the net is disallowed, free kick to the defenders
    (`referee.dribbled_goal`). Off (``ignore``) by default; ``matches/krsbi.toml`` accepts it."""

    # -- set pieces (issue 12)
    ball_holding: str = Verdict.ACCEPT
    """MSL: a robot's handler covers more than a third of the held ball's diameter
    (`referee.ball_holding`)."""
    goalkeeper_contact: str = Verdict.ACCEPT
    """MSL: an opponent drives into the goalkeeper inside its own goal area
    (`referee.goalkeeper_protection`)."""

    def __post_init__(self) -> None:
        allowed = [str(v) for v in Verdict]
        for item in fields(self):
            value = getattr(self, item.name)
            require(value in allowed, f"{item.name} must be one of {allowed}, got {value!r}")

    def verdicts(self) -> dict[str, Verdict]:
        """Every event kind with a verdict other than accept (kinds not listed are accepted)."""
        chosen = {item.name: Verdict(getattr(self, item.name)) for item in fields(self)}
        return {kind: verdict for kind, verdict in chosen.items() if verdict is not Verdict.ACCEPT}


_MAY_BE_ZERO = frozenset(
    {"half_time_break", "restart_delay", "pushing_time", "contact_margin", "free_kick_line_distance",
     "line_restart_inset"}
)
"""`MatchRules` numbers that may be 0; every other one must be > 0."""
_SWITCHES = frozenset({"penalty_kicks", "knockout"})
"""`MatchRules` fields that are true/false switches, not numbers."""


@dataclass(frozen=True, slots=True)
class MatchRules:
    """Referee configuration: durations (s), distances (m), speeds (m/s) and what to do with each
    kind of judgement (`events`).

    The robots' and ball's sizes are not here: they are the match's specs (`Bodies`).

    Defaults follow the RoboCup MSL rules where they give a number; simulator-only choices
    (a short half-time break, the restart delay) say so.
    """

    half_duration: float = 600.0
    """Playing time per half, s (clock runs in PLAY and restart modes)."""
    half_time_break: float = 5.0
    """Break between halves, s (a simulator needs no 15 min break)."""
    restart_delay: float = 2.0
    """Time from a stoppage to the start signal, s: the robots are held and placed meanwhile."""
    restart_timeout: float = 7.0
    """MSL 7 s rule: after the start signal the ball is in play after this long even if the
    restart was not taken, s."""
    kickoff_travel: float = 0.5
    """Ball travel from its spot that puts a restart's ball in play, m (MSL kick-off rule;
    used for every restart)."""
    stuck_time: float = 15.0
    """Ball moving less than stuck_distance for this long in PLAY → dropped ball, s."""
    stuck_distance: float = 0.5
    """m."""
    lock_time: float = 5.0
    """Two or more robots in contact with the ball for this long in PLAY (the ball locked
    between them) → dropped ball, s (simulator choice: MSL gives the referee no number)."""
    dribble_limit: float = 3.0
    """Greatest distance a robot may move from the point it gained the ball while holding it, m."""
    backward_dribble_limit: float = 2.0
    """Greatest accumulated movement against its facing while holding the ball, m."""
    penalty_area_time: float = 10.0
    """Longest continuous stay of the one allowed defender/attacker in a penalty area, s."""
    pushing_speed: float = 0.3
    """Speed toward an opponent in contact above which a robot is pushing, m/s."""
    pushing_time: float = 1.0
    """How long the push must last to be a foul, s."""
    contact_margin: float = 0.02
    """Robots are in contact when their centres are closer than 2·robot_radius + this, m
    (the radius is the match's `Bodies.robot_radius`)."""
    opponent_distance: float = 3.0
    """Least distance of the opponents from the ball at a restart, m (MSL)."""
    teammate_distance: float = 2.0
    """Least distance of the restarting team's other robots from the ball, m (MSL kick-off)."""
    dropped_ball_distance: float = 1.0
    """Least distance of every robot from the ball at a dropped ball, m (MSL)."""
    dropped_ball_line_distance: float = 1.0
    """A dropped ball is put at least this far inside the lines, m."""
    free_kick_line_distance: float = 0.5
    """A free kick is put at least this far inside the lines, m (our choice)."""
    line_restart_inset: float = 0.3
    """Throw-ins and corners are put this far inside the lines, m. MSL puts the ball on the
    line; a robot that takes a restart by driving into the ball would push a ball on the line
    straight out again, so ours starts a little inside (our choice)."""
    placement_spacing: float = 0.6
    """Least centre distance between robots in `placements`, m."""
    free_roll_distance: float = 1.0
    """MSL RC-10.1.2: after a team regains the ball in its own half, a team-mate must receive it
    in the opponent half after it rolled freely (touched by nobody) at least this far, m, before
    a goal of that team counts."""
    events: EventHandling = field(default_factory=EventHandling)
    """What the referee does with each kind of judgement: ``[rules.events]``."""
    # -- set pieces (issue 12)
    penalty_kicks: bool = True
    """A penalty foul (`robosoccer.game.PENALTY_FOUL_KINDS`) by a robot in its own penalty
    area gives the other team a penalty kick from the penalty mark (MSL, FIFA Law 14); false:
    a free kick moved out of the area, as for every other foul."""
    knockout: bool = False
    """A knock-out match: a draw at full time goes to a penalty shoot-out (`referee.shootout`):
    five kicks each, alternately, then sudden death; its goals are kept apart from the score."""

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if item.name == "events":
                continue
            if item.name in _SWITCHES:
                require(isinstance(value, bool), f"{item.name} must be true or false, got {value!r}")
                continue
            require(isinstance(value, int | float) and math.isfinite(value), f"{item.name} must be a finite number")
            # durations up to a day; distances (m) and speeds (m/s) up to 1 km(/s), past any pitch or robot
            is_duration = item.name.endswith(("_duration", "_break", "_delay", "_timeout", "_time"))
            high, unit = (DAY_S, "s") if is_duration else (1000.0, "m/s" if item.name.endswith("_speed") else "m")
            allowed = Range(0.0, high, unit, open_low=item.name not in _MAY_BE_ZERO)
            require(value in allowed, f"{item.name} must be {allowed}, got {value!r}")

    def check_bodies(self, bodies: Bodies) -> None:
        """Raise ``ValueError`` unless these distances leave room for robots and ball of ``bodies``
        (`robosoccer.match_config.MatchConfig` calls it: only the match knows both)."""
        reach = bodies.robot_radius + bodies.ball_radius
        require(self.placement_spacing >= 2 * bodies.robot_radius, "placement_spacing must be >= 2 * robot_radius")
        require(self.dropped_ball_distance > reach, "dropped_ball_distance must keep robots off the ball")
        require(
            min(self.teammate_distance, self.opponent_distance) > reach,
            "restart distances must keep robots off the ball",
        )

