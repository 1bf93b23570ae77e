"""`robosoccer.game.fast` against its reference: each class's own constructor, field by field."""

from __future__ import annotations

import dataclasses
import math
import struct

import pytest
from hypothesis import given
from hypothesis import strategies as st

from referee.state_machine import elapse
from robosoccer.game import GameState, PlayMode, RobotView, Snapshot, Team, fast
from robosoccer.sense import BallView, MateView, OpponentView, RefereeView, Sense

floats = st.floats(allow_nan=True, allow_infinity=True)


def _bits(value: object) -> object:
    """``value`` with every float as its bit pattern (−0.0 ≠ 0.0, NaN == NaN)."""
    if isinstance(value, float):
        return struct.pack("<d", value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return (type(value), [_bits(getattr(value, f.name)) for f in dataclasses.fields(value)])
    return value


def _same(made: object, reference: object) -> None:
    assert type(made) is type(reference)
    assert _bits(made) == _bits(reference)


@given(st.booleans(), floats, floats, floats, floats, floats)
def test_ball_view(visible: bool, x: float, y: float, bearing: float, distance: float, age: float) -> None:
    values = (visible, x, y, bearing, distance, age)
    _same(fast.new_ball_view(*values), BallView(*values))


@given(st.integers(0, 10), floats, floats, floats, st.booleans())
def test_mate_view(number: int, x: float, y: float, heading: float, holds: bool) -> None:
    values = (number, x, y, heading, holds)
    _same(fast.new_mate_view(*values), MateView(*values))


@given(floats, floats)
def test_opponent_view(x: float, y: float) -> None:
    _same(fast.new_opponent_view(x, y), OpponentView(x, y))


@given(st.sampled_from(list(Team)), st.integers(0, 10), floats, floats, floats, floats, floats, st.booleans(),
       st.booleans())
def test_robot_view(team: Team, number: int, x: float, y: float, angle: float, vx: float, vy: float, held: bool,
                    keeper: bool) -> None:
    values = (team, number, x, y, angle, vx, vy, held, keeper)
    made = fast.new_robot_view(*values)
    _same(made, RobotView(*values))
    with pytest.raises(dataclasses.FrozenInstanceError):
        made.x = 0.0  # type: ignore[misc]
    assert dataclasses.replace(made, x=1.0) == dataclasses.replace(RobotView(*values), x=1.0)


def test_referee_view_and_sense() -> None:
    box = ("play", 1, 2, 3.5, 2, "own", (1.0, -2.0), False)
    _same(fast.new_referee_view(*box), RefereeView(*box))
    ball = BallView(True, 1.0, 2.0, 0.1, 2.2, 0.0)
    values = (1.0, 2, -0.0, 1.5, 0.25, True, ball, (MateView(1, 0.0, 0.0, 0.0, False),), (OpponentView(1.0, 1.0),),
              RefereeView(*box), 61.5)
    _same(fast.new_sense(*values), Sense(*values))


def test_only_plain_fields_and_no_checks_unless_asked() -> None:
    with pytest.raises(ValueError, match="__post_init__"):
        fast.slot_constructor(GameState)



def test_snapshot_gets_an_empty_holders_cache() -> None:
    views = (RobotView(Team.CYAN, 1, 0.5, 0.0, has_ball=True),)
    made = fast.new_snapshot(1.0, 2.0, 3.0, 0.1, -0.0, views, ((Team.CYAN, 1),))
    _same(made, Snapshot(1.0, 2.0, 3.0, 0.1, -0.0, views, ((Team.CYAN, 1),)))
    assert made._holders is None and made.holders() == views and made._holders == views

@given(st.sampled_from(list(PlayMode)), st.floats(0.0, 1e6), st.floats(0.0, 1e6), st.floats(0.0, 10.0))
def test_elapse_equals_replace(mode: PlayMode, clock: float, mode_time: float, dt: float) -> None:
    pending = mode in (PlayMode.STOPPED, PlayMode.HALF_TIME)
    restart = mode not in (PlayMode.PLAY, PlayMode.FULL_TIME)
    dropped = mode is PlayMode.DROPPED_BALL
    state = GameState(
        mode=mode, score=(1, 2), clock=clock, half=2, next_mode=PlayMode.CORNER if pending else None,
        restart_team=Team.CYAN if restart and not dropped else None, restart_spot=(1.0, 2.0) if restart else None,
        mode_time=mode_time, last_touch=(Team.MAGENTA, 3), ball_start=None,
    )
    live = mode.is_live
    expected = dataclasses.replace(state, clock=clock + dt if live else clock, mode_time=mode_time + dt)
    _same(elapse(state, dt), expected)


@pytest.mark.parametrize("dt", [-0.1, math.nan, math.inf])
def test_elapse_rejects_a_bad_dt(dt: float) -> None:
    with pytest.raises(ValueError, match="dt must be a finite number >= 0"):
        elapse(GameState(), dt)


def test_elapse_that_overflows_raises_the_states_error() -> None:
    with pytest.raises(ValueError, match="mode_time must be >= 0"):
        elapse(GameState(mode_time=1.7e308), 1.7e308)
