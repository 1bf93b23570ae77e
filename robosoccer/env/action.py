"""Action formats: a policy's action → the robot's `Command`, clipped the way the motion layer clips.

``"dict"`` (`DictActions`) is faithful to the robot: the paper's four parameters plus the kick,
in the paper's units (see `robosoccer.command` and docs/robot.md)::

    state        Discrete(5)            motion state 0–4
    heading_deg  Box(−180, 360, (1,))   state 1: direction of travel 0..360° CCW from the front;
                                        2: turn rate ±180 (positive = clockwise); 3: curve ±90;
                                        4: rotate about the ball ±180 (positive = right)
    speed_rpm    Box(0, 350, (1,))      wheel speed, rpm
    handler      Discrete(2)            ball-handler wheels on
    kick         Box(0, 1, (1,))        kicker power (0 = no kick)

The heading box is the union of the per-state ranges (`STATE_HEADING_LIMITS_DEG`); a value
outside the chosen state's range is clipped into it. Missing keys take the neutral value (state
0, heading 0, speed 0, handler off, no kick); unknown keys raise.

``"box"`` (`BoxActions`) is one flat ``Box(−1, 1, (5,), float32)`` for continuous-control
libraries, mapped affinely so that every point of the box is a valid command and 0 is neutral::

    a[0] state        five equal bins: [−1, −0.6) → 0, [−0.6, −0.2) → 1, [−0.2, 0.2) → 2,
                      [0.2, 0.6) → 3, [0.6, 1] → 4
    a[1] heading_deg  a · 180 in states 1, 2, 4 (state 1 taken mod 360: 0 = straight ahead,
                      ±1 = straight back, +0.5 = to the left); a · 90 in state 3; ignored in 0
    a[2] speed_rpm    (a + 1) / 2 · 350
    a[3] handler      on if a > 0
    a[4] kick         max(0, a): a ≤ 0 is no kick, else the power

Out of range: numbers outside the space (or not finite) are clipped — for ``"box"`` into
[−1, 1], non-finite to 0, before the mapping; for ``"dict"`` by `Command.clipped`, whose rules
the motion layer follows. ``decode`` reports whether anything was clipped; the environment
counts it in ``infos``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, Protocol

import numpy as np
from gymnasium import spaces

from robosoccer.command import MAX_SPEED_RPM, STATE_HEADING_LIMITS_DEG, STOP, Command

HEADING_LOW_DEG = min(low for state, (low, _) in STATE_HEADING_LIMITS_DEG.items() if state)
HEADING_HIGH_DEG = max(high for state, (_, high) in STATE_HEADING_LIMITS_DEG.items() if state)
"""The dict format's heading bounds: the union of the ranges of states 1–4 (−180..360°)."""

BOX_HEADING_SCALE_DEG: dict[int, float] = {0: 0.0, 1: 180.0, 2: 180.0, 3: 90.0, 4: 180.0}
"""Degrees per unit of ``a[1]`` in the box format, per state."""

DICT_KEYS = ("state", "heading_deg", "speed_rpm", "handler", "kick")


class ActionFormat(Protocol):
    """Turns one agent's action into a `Command`."""

    name: str

    def space(self) -> spaces.Space[Any]:
        """A new space object describing the actions."""

    def decode(self, action: Any) -> tuple[Command, bool]:
        """The command for ``action`` and whether any number had to be clipped."""


def _number(value: Any, key: str) -> float:
    """A scalar (or one-element array) as a float; NaN/inf pass through for clipping."""
    if isinstance(value, np.ndarray):
        if value.size != 1:
            raise ValueError(f"action '{key}' must be one number, got shape {value.shape}")
        value = value.item()
    if type(value) is float:  # the common case (a plain number, a float array's item): as is
        return value
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"action '{key}' must be a number, got {value!r}") from None


def _is_stop(state: int, heading: float, speed: float, handler: bool, kick: float) -> bool:
    """Whether a command of these (in-range) fields would equal `STOP`: then the shared `STOP`
    is sent (the referee counts only non-STOP commands as held), and nothing is built."""
    return state == 0 and heading == 0.0 and speed == 0.0 and not handler and kick == 0.0


def _limit(value: float, low: float, high: float) -> float:
    """`Command.clipped`'s rule for one number: into [low, high], non-finite → 0 (or ``low``
    if 0 is outside the range)."""
    if not math.isfinite(value):
        return 0.0 if low <= 0.0 <= high else low
    return min(high, max(low, value))


_DICT_KEY_SET = frozenset(DICT_KEYS)


class DictActions:
    """The paper's parameters and the kick, in the paper's units."""

    name = "dict"

    def space(self) -> spaces.Dict:
        return spaces.Dict(
            {
                "state": spaces.Discrete(5),
                "heading_deg": spaces.Box(HEADING_LOW_DEG, HEADING_HIGH_DEG, (1,), np.float32),
                "speed_rpm": spaces.Box(0.0, MAX_SPEED_RPM, (1,), np.float32),
                "handler": spaces.Discrete(2),
                "kick": spaces.Box(0.0, 1.0, (1,), np.float32),
            }
        )

    def decode(self, action: Mapping[str, Any]) -> tuple[Command, bool]:
        """`Command.clipped` of the action's numbers, its rules applied here in one pass (the
        result is the same command; `tests/env/test_env_actions.py` compares the two)."""
        if not isinstance(action, Mapping):
            raise ValueError(f"a dict action must be a mapping with keys {DICT_KEYS}, got {type(action).__name__}")
        if not _DICT_KEY_SET.issuperset(action):
            for key in action:
                if key not in DICT_KEYS:
                    raise ValueError(f"unknown action key {key!r} (known: {', '.join(DICT_KEYS)})")
        get = action.get
        raw_state = _number(get("state", 0), "state")
        raw_heading = _number(get("heading_deg", 0.0), "heading_deg")
        raw_speed = _number(get("speed_rpm", 0.0), "speed_rpm")
        raw_handler = _number(get("handler", 0), "handler")
        raw_kick = _number(get("kick", 0.0), "kick")
        # Command.clipped: the state clipped to 0..4 and truncated (non-finite → 0), the other
        # numbers into their ranges (the heading's depends on the state), non-finite → 0.
        state = int(min(4.0, max(0.0, raw_state))) if math.isfinite(raw_state) else 0
        low, high = STATE_HEADING_LIMITS_DEG[state]
        # strictly inside a range, the rule returns the number itself (at a bound or outside, or
        # for −0.0 at a bound of 0.0, `_limit` decides)
        heading = raw_heading if low < raw_heading < high else _limit(raw_heading, low, high)
        speed = raw_speed if 0.0 < raw_speed < MAX_SPEED_RPM else _limit(raw_speed, 0.0, MAX_SPEED_RPM)
        handler = raw_handler != 0.0
        kick = raw_kick if 0.0 < raw_kick < 1.0 else _limit(raw_kick, 0.0, 1.0)
        clipped = (
            state != raw_state
            or heading != raw_heading
            or speed != raw_speed
            or raw_handler not in (0.0, 1.0)
            or kick != raw_kick
        )
        if _is_stop(state, heading, speed, handler, kick):
            return STOP, clipped
        return Command(state, heading, speed, handler, kick), clipped


class BoxActions:
    """One flat [−1, 1]⁵ box, mapped affinely onto the command (see the module docstring)."""

    name = "box"

    def space(self) -> spaces.Box:
        return spaces.Box(-1.0, 1.0, (5,), np.float32)

    def decode(self, action: Any) -> tuple[Command, bool]:
        if type(action) is np.ndarray and action.shape == (5,) and action.dtype in _EXACT_DTYPES:
            values = action.tolist()  # already float: the same numbers as the float64 route below
        else:
            values = np.asarray(action, dtype=np.float64).reshape(-1).tolist()
            if len(values) != 5:
                raise ValueError(
                    f"a box action has 5 numbers (state, heading, speed, handler, kick), got {len(values)}"
                )
        a_state, a_heading, a_speed, a_handler, a_kick = values
        # NaN fails every comparison, so only five finite in-range numbers skip the clipping loop.
        inside = (
            -1.0 <= a_state <= 1.0
            and -1.0 <= a_heading <= 1.0
            and -1.0 <= a_speed <= 1.0
            and -1.0 <= a_handler <= 1.0
            and -1.0 <= a_kick <= 1.0
        )
        clipped = False
        if not inside:
            for i, value in enumerate(values):
                if not math.isfinite(value):
                    values[i] = 0.0
                    clipped = True
                elif not -1.0 <= value <= 1.0:
                    values[i] = 1.0 if value > 0 else -1.0
                    clipped = True
            a_state, a_heading, a_speed, a_handler, a_kick = values
        state = min(4, int((a_state + 1.0) * 2.5))
        heading = a_heading * BOX_HEADING_SCALE_DEG[state]
        if state == 1:
            heading %= 360.0
        speed = (a_speed + 1.0) * 0.5 * MAX_SPEED_RPM
        handler = a_handler > 0.0
        kick = max(0.0, a_kick)
        if _is_stop(state, heading, speed, handler, kick):
            return STOP, clipped
        # Every point of [−1, 1]⁵ maps into range, so the validating constructor never raises.
        return Command(state, heading, speed, handler, kick), clipped


_EXACT_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))
"""Box-action dtypes whose ``tolist()`` gives exactly the numbers of a float64 conversion."""


ACTION_FORMATS: dict[str, type[DictActions] | type[BoxActions]] = {"dict": DictActions, "box": BoxActions}
"""Action formats by name (the ``action_format`` argument)."""
