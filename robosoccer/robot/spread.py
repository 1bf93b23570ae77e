"""Manufacturing spread: how each built robot differs from the drawing (`SpreadSpec`).

`draw` takes one seeded generator and draws, for every robot and each of its wheels A, B, C, in
this order (each an (n, 3) array, uniform within ± the tolerance):

1. the motor's back-EMF (= torque) constant, a factor on k (`SpreadSpec.motor_tolerance`);
2. its armature resistance, a factor on R (the same tolerance, drawn apart);
3. the motors' direction asymmetry a: k·(1 − a/2) turning forward, k·(1 + a/2) backward
   (`SpreadSpec.direction_tolerance`, brush timing), one draw per robot (n,) for its three
   motors, repeated across the wheels;
4. the wheel's rolling radius, a factor on r (`SpreadSpec.wheel_radius_tolerance`);
5. its mounting angle, degrees added to `WheelSpec.angles_deg` (contact and drive direction
   turn together about the body centre; `SpreadSpec.mounting_tolerance_deg`);
6. its encoder's starting phase, in counts, uniform in [0, 1) (`SpreadSpec.encoder_phase`;
   zeros when off, nothing drawn).

The firmware knows none of it (its kinematics, encoder scale and feed-forward are nominal), so a
robot drifts, and turns a little faster one way than the other, as the paper's robot does. The
draws go into the record's header (`Spread.to_record`), so a record says which robots played;
a re-simulation draws them again from the seed, bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any

import numpy as np
from numpy.typing import NDArray

from robosoccer.robot.spec import SpreadSpec

Array = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class Spread:
    """Every robot's drawn differences, (n, 3) per quantity (robot, wheel A/B/C); see the module docstring."""

    back_emf: Array
    """Factor on the motor's back-EMF constant k (1 = nominal)."""
    resistance: Array
    """Factor on its armature resistance R."""
    direction: Array
    """Relative back-EMF difference a between the motors' directions (k·(1 ∓ a/2) forward/backward);
    one value per robot, the same in its three columns."""
    radius: Array
    """Factor on the wheel's rolling radius."""
    mounting_deg: Array
    """Mounting angle error of the wheel, deg CCW."""
    encoder_phase: Array
    """Encoder's starting phase, counts in [0, 1)."""

    @classmethod
    def ideal(cls, n: int) -> Spread:
        """``n`` robots exactly as drawn: factors 1, offsets 0."""
        ones, zeros = np.ones((n, 3)), np.zeros((n, 3))
        return cls(ones, ones.copy(), zeros, ones.copy(), zeros.copy(), zeros.copy())

    def to_record(self) -> dict[str, Any]:
        """The draws as plain nested lists (robot, wheel), for the record's header."""
        return {f.name: getattr(self, f.name).tolist() for f in fields(self)}


def draw(spec: SpreadSpec, rng: np.random.Generator, n: int) -> Spread:
    """``n`` robots' spread from ``rng``, in the module docstring's order."""
    shape = (n, 3)

    def within(tolerance: float) -> Array:
        return rng.uniform(-tolerance, tolerance, size=shape) + 0.0

    back_emf = 1.0 + within(spec.motor_tolerance)
    resistance = 1.0 + within(spec.motor_tolerance)
    per_robot = rng.uniform(-spec.direction_tolerance, spec.direction_tolerance, size=(n, 1)) + 0.0
    direction = np.repeat(per_robot, 3, axis=1)
    radius = 1.0 + within(spec.wheel_radius_tolerance)
    mounting = within(spec.mounting_tolerance_deg)
    phase = rng.uniform(0.0, 1.0, size=shape) if spec.encoder_phase else np.zeros(shape)
    return Spread(back_emf, resistance, direction, radius, mounting, phase)
