"""`RobotSpec` and its parts: every physical and firmware parameter of the simulated robot.

Defaults are the robot of the paper (seed/000, Table 1 and §II). Where the paper is silent the
value is a plausible one with its reason written next to it; `docs/robot.md` collects the
conventions. All fields are SI unless the name carries a unit suffix (``_rpm``, ``_deg``,
``_pwm``), which marks the paper's own firmware units.

Body frame: x forward (through the ball handler), y to the left, angles counter-clockwise.

Every number is declared with its allowed range (`robosoccer.config.bounded`), checked in
``__post_init__``; NaN and ±inf lie outside every range. The bounds span every wheeled soccer
robot from a 1 kg toy to a 200 kg platform rather than this one robot: wheels 0.01–0.5 m in
radius, motors up to 100 V, 1000 N·m and 1000 A, gear ratios 1–1000, 16-bit PWM at most, gains,
forces and stiffnesses well past any tuning that still lets the ball handler hold a ball at the
300 Hz physics step, durations up to a day. Past them a value is a typo (or an attack) and
would only hand the physics engine an absurd number.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from robosoccer.config import DAY_S, bounded, check_ranges, require
from robosoccer.units import RPM_TO_RAD_S


@dataclass(frozen=True, slots=True)
class MotorSpec:
    """DC motor with planetary gearbox, referred to the gearbox output shaft (the wheel axle).

    The motor is described by its own constants, fitted to the paper's motor (Table 1: 24 V,
    500 rpm no load, 2.45 N·m, 4 A, 60 W) at the datasheet's ``rated_voltage``, and does not
    change with the battery (`BatterySpec`, whose sagging voltage the driver switches). A linear
    motor has back-EMF (= torque) constant ``k = V_rated / ω₀`` = 0.4584 N·m/A from the
    no-load speed, and armature resistance ``R = V_rated·k / T_stall`` = 1.375 Ω. Table 1's
    2.45 N·m and 4 A are catalogue *rated* (continuous) figures, not the stall point: k × 4 A =
    1.8 N·m, and rated torque of such gearmotors is ~30 % of stall, so the stall torque is taken
    as 8 N·m (17.5 A at stall, ~100 W peak output). The driver (an H-bridge of the BTS7960
    class) limits the current to ``current_limit``; 4 A is only the motor's continuous rating.
    """

    rated_voltage: float = bounded(24.0, 1.0, 100.0, "V")
    """Voltage at which the datasheet's no-load speed and stall torque are given, V (Table 1).
    Only the motor's constants come from it; the voltage on the motor is the battery's."""
    no_load_speed_rpm: float = bounded(500.0, 1.0, 100_000.0, "rpm")
    """Output-shaft speed at ``rated_voltage`` and no load, rpm (Table 1)."""
    stall_torque: float = bounded(8.0, 0.0, 1000.0, "N·m", open_low=True)
    """Output torque at ``rated_voltage`` and zero speed, N·m (rated 2.45 N·m ≈ 30 % of stall)."""
    current_limit: float = bounded(20.0, 0.0, 1000.0, "A", open_low=True)
    """Driver current limit, A (magnitude); peaks, not the 4 A continuous rating."""
    friction_torque: float = bounded(0.05, 0.0, 100.0, "N·m")
    """Coulomb friction of motor and gearbox at the output, N·m (≈2 % of rated torque)."""
    viscous_friction: float = bounded(0.002, 0.0, 10.0, "N·m·s/rad")
    """Viscous friction at the output, N·m per rad/s."""
    gear_ratio: float = bounded(19.2, 1.0, 1000.0)
    """Planetary gearbox reduction (PG45 catalogue value that gives 500 rpm from a ~9,600 rpm motor)."""
    pwm_max: float = bounded(255.0, 1.0, 65_535.0)
    """Full-scale PWM of the Arduino's 8-bit ``analogWrite``; PWM/pwm_max is the duty cycle."""

    def __post_init__(self) -> None:
        check_ranges(self)

    @property
    def back_emf_constant(self) -> float:
        """Output-referred back-EMF (= torque) constant k = V_rated / ω₀, V·s/rad = N·m/A."""
        return self.rated_voltage / (self.no_load_speed_rpm * RPM_TO_RAD_S)

    @property
    def resistance(self) -> float:
        """Armature resistance R, Ω, from the datasheet's stall point: T_stall = k·V_rated/R."""
        return self.back_emf_constant * self.rated_voltage / self.stall_torque


OCV_POINTS = 11
"""Points of `BatterySpec.cell_ocv`: every 10 % of charge from 0 to 100 %."""
LIPO_CELL_OCV = (3.27, 3.69, 3.73, 3.77, 3.80, 3.84, 3.87, 3.95, 4.02, 4.11, 4.20)
"""Open-circuit voltage of one LiPo cell at rest, V, at 0, 10, …, 100 % state of charge: the
usual resting-voltage chart of RC LiPo packs (4.20 V full, 3.7 V nominal near 10 %, a steep
knee below it)."""


@dataclass(frozen=True, slots=True)
class BatterySpec:
    """The robot's battery: a source with a charge-dependent voltage and an internal resistance.

    Default: a 6S LiPo of 5 Ah, the usual pack of a "24 V" robot: 25.2 V full, 22.2 V nominal,
    19.6 V empty at rest. Terminal voltage (`robosoccer.physics.battery`):

        V = cells · OCV(SoC) − I · R_int

    with OCV interpolated linearly in ``cell_ocv`` and I the current the motor drivers draw
    (the duty-weighted motor currents; regeneration is not stored, see docs/robot.md). The state
    of charge falls by I·dt / capacity.
    """

    cells: int = bounded(6, 1, 30)
    """Cells in series (6S: 22.2 V nominal)."""
    cell_ocv: tuple[float, ...] = bounded(LIPO_CELL_OCV, 1.0, 5.0, "V")
    """One cell's open-circuit voltage at 0, 10, …, 100 % charge (11 values, increasing), V."""
    internal_resistance: float = bounded(0.08, 0.0, 10.0, "Ω")
    """Internal resistance of the whole pack, Ω (a 5 Ah 6S pack of the 20–30 C class: 10–15 mΩ
    per cell plus wiring, connectors and the drivers' MOSFETs)."""
    capacity: float = bounded(5.0, 0.0, 1000.0, "Ah", open_low=True)
    """Charge of a full pack, Ah."""
    initial_level: float = bounded(100.0, 0.0, 100.0, "%")
    """State of charge at the start of a match (or drill), percent."""

    def __post_init__(self) -> None:
        check_ranges(self)
        require(len(self.cell_ocv) == OCV_POINTS, f"cell_ocv needs {OCV_POINTS} values (0, 10, …, 100 %)")
        require(
            all(a < b for a, b in zip(self.cell_ocv, self.cell_ocv[1:], strict=False)),
            f"cell_ocv must increase with the charge, got {self.cell_ocv!r}",
        )

    def level_at(self, volts: float) -> float:
        """The charge, percent, at which the pack rests at ``volts`` (clipped to 0–100 %)."""
        per_cell = volts / self.cells
        curve = self.cell_ocv
        if per_cell <= curve[0]:
            return 0.0
        for k in range(OCV_POINTS - 1):
            if per_cell <= curve[k + 1]:
                return 100.0 * (k + (per_cell - curve[k]) / (curve[k + 1] - curve[k])) / (OCV_POINTS - 1)
        return 100.0

    def open_circuit_voltage(self, level: float) -> float:
        """The pack's voltage at rest at ``level`` percent of charge, V."""
        x = min(max(level, 0.0), 100.0) / 100.0 * (OCV_POINTS - 1)
        k = min(int(x), OCV_POINTS - 2)
        a, b = self.cell_ocv[k], self.cell_ocv[k + 1]
        return self.cells * (a + (b - a) * (x - k))


@dataclass(frozen=True, slots=True)
class WheelSpec:
    """The three omni wheels: size, placement, inertia and wheel–floor traction.

    Placement: wheel A front-left at +60°, B front-right at −60°, C at the back (180°), each at
    ``placement_radius`` from the body centre; a positive wheel speed drives the chassis along
    the counter-clockwise tangent (so all three positive turn the robot left). This is the
    placement in which the paper's equations (1)–(3) with heading measured counter-clockwise and
    its state 3 (a right turn keeps A at Sp and slows B, eqs. 5–6) both hold: A must be the
    outer wheel of a right turn.
    """

    radius: float = bounded(0.0873, 0.01, 0.5, "m")
    """Wheel radius, m. The paper gives none; 350 rpm at 3.2 m/s (state 1 moves the chassis at
    the wheel's rim speed) means r = 3.2 / (350·2π/60) = 0.0873 m, a 175 mm omni wheel."""
    placement_radius: float = bounded(0.175, 0.01, 1.0, "m")
    """Distance of each wheel's floor contact from the body centre, m. The paper gives none; a
    175 mm wheel with its 0.125 m motor must fit inside the 0.255 m footprint radius, and state 4's
    pattern (B off, A slow, C fast) pivots about the held ball only if the ball centre lies near
    2 × this radius (docs/robot.md, "state 4")."""
    angles_deg: tuple[float, float, float] = bounded((60.0, -60.0, 180.0), -360.0, 360.0, "deg")
    """Angular positions of wheels A, B, C in the body frame, degrees CCW from forward."""
    inertia: float = bounded(0.003, 1e-5, 1.0, "kg·m²")
    """Rotational inertia about the axle, kg·m²: a ~0.35 kg omni wheel (≈1.3e-3) plus the motor
    rotor reflected through the gearbox (≈4.5e-6 kg·m² × 19.2² ≈ 1.7e-3)."""
    friction_coefficient: float = bounded(0.9, 0.0, 2.0, open_low=True)
    """Wheel–floor friction along the drive direction: rubber rollers on carpet, 0.8–1.0."""
    slip_speed: float = bounded(0.3, 0.01, 10.0, "m/s")
    """Slip speed v_s at which traction reaches 76 % of μ·N, m/s (carpet pile and roller rubber
    yield over tenths of m/s; rubber-on-carpet traction curves peak at 10–20 % slip)."""
    roller_drag: float = bounded(0.02, 0.0, 1.0)
    """Rolling resistance of the free rollers sideways, as a fraction of the wheel's load."""
    rolling_resistance: float = bounded(0.01, 0.0, 1.0)
    """Rolling resistance of the wheel along its drive direction, fraction of load."""

    def __post_init__(self) -> None:
        require(len(self.angles_deg) == 3, "angles_deg needs three wheels")
        check_ranges(self)
        a, b, c = (math.radians(angle) for angle in self.angles_deg)
        spread = abs(math.sin(b - a) + math.sin(c - b) + math.sin(a - c))
        require(spread >= 0.5, f"angles_deg must spread the wheels around the body, got {self.angles_deg!r}")


@dataclass(frozen=True, slots=True)
class EncoderSpec:
    """Incremental encoder on the motor shaft (Table 1: 7 PPR), read by the second Arduino.

    Counted in quadrature (×4, as Arduino encoder libraries do), so one output revolution gives
    ``ppr × 4 × gear_ratio`` counts. The speed is the count difference over one PID period, so it
    is quantized to 60 / (counts_per_rev × period) rpm.
    """

    ppr: int = bounded(7, 1, 100_000)
    """Pulses per motor revolution per channel."""
    quadrature: int = 4
    """Edges counted per pulse (4 = both edges of both channels)."""

    def __post_init__(self) -> None:
        check_ranges(self)
        require(self.quadrature in (1, 2, 4), "quadrature must be 1, 2 or 4")


@dataclass(frozen=True, slots=True)
class PidSpec:
    """Wheel speed PID of the first Arduino (paper §II.B, eq. 9; gains from §III.A).

    Form: incremental, ``pwm += Kp·e + Ki·S·T + Kd·(e − e_prev) + F`` with e the speed error in
    rpm and pwm clamped to ±pwm_max each period (`robosoccer.robot.pid`). The paper tuned Ki = 0;
    in the positional form a 0.05 PWM/rpm proportional term alone could not hold any speed
    (350 rpm needs ~180 PWM), so the firmware must accumulate its output, which this form does.

    F is the set-point ramp's feed-forward (`robosoccer.robot.pid.feedforward`): Kv per rpm the
    ramp moves the set point and Ka per rpm/s of its slope, with the firmware's figures of its
    robot computed from the nominal spec (`robosoccer.physics.params.feedforward_gains`):

        Kv = pwm_max · k / V_rated          (PWM that holds 1 rpm more against the back-EMF)
        Ka = pwm_max · R / (k · V_rated) · J  (PWM whose current accelerates the load J by 1 rpm/s)

    with J = m·r²/1.5 + J_wheel the chassis mass reflected to one wheel for a translation (three
    wheels 120° apart share it isotropically). Without it the accumulated output lags the ramp and
    overshoots when the ramp ends (+7 % on the floor at 350 rpm; docs/robot.md).
    """

    kp: float = bounded(0.05, 0.0, 100.0)
    """PWM counts per rpm of error, per period."""
    ki: float = bounded(0.0, 0.0, 100.0)
    """PWM counts per rpm·s of accumulated error, per period (0 in the paper)."""
    kd: float = bounded(0.01, 0.0, 100.0)
    """PWM counts per rpm of error change, per period."""
    feedforward: float = bounded(1.0, 0.0, 2.0)
    """Scale of the ramp's feed-forward F (1: the firmware's figures of this robot; 0: the plain
    PID, which overshoots the ramp's end on the floor)."""

    def __post_init__(self) -> None:
        check_ranges(self)


@dataclass(frozen=True, slots=True)
class MotionSpec:
    """Constants of the five-state motion controller (paper §II.A), in the paper's units."""

    max_speed_rpm: float = bounded(350.0, 0.0, 100_000.0, "rpm", open_low=True)
    """Largest accepted speed parameter, rpm (states 1 and 3)."""
    accel_limit_rpm_s: float = bounded(200.0, 0.0, 1e6, "rpm/s", open_low=True)
    """Fastest change of a wheel set point, rpm/s, in states 1–4 (state 0 drops them at once;
    every wheel moves in proportion, along a straight line in wheel-speed space). The paper tuned its PID
    for no overshoot because a wheel spun up fast slips (§II.B); with its gains the PID alone
    spins a wheel to 220 rpm in 0.15 s, far beyond the ~4 m/s² traction gives 21 kg, so the
    firmware must ramp set points. 200 rpm/s (1.9 m/s² at the rim) keeps every motor out of
    PWM saturation while it accelerates the robot in any direction."""
    state2_heading_min_deg: float = bounded(1.0, 0.0, 360.0, "deg", open_low=True)
    """Hmin of eq. (4)."""
    state2_heading_max_deg: float = bounded(180.0, 0.0, 360.0, "deg", open_low=True)
    """Hmax of eq. (4)."""
    state2_pwm_min: float = bounded(7.8, 0.0, 65_535.0)
    """Smin of eq. (4): PWM of the slowest rotation (the paper found it by trial and error)."""
    state2_pwm_max: float = bounded(29.1, 0.0, 65_535.0)
    """Smax of eq. (4): PWM of the fastest rotation (trial and error, as in the paper)."""
    state3_heading_min_deg: float = bounded(1.0, 0.0, 360.0, "deg", open_low=True)
    """Hmin of eqs. (6)–(7)."""
    state3_heading_max_deg: float = bounded(90.0, 0.0, 360.0, "deg", open_low=True)
    """Hmax of eqs. (6)–(7)."""
    state3_speed_min_rpm: float = bounded(0.0, 0.0, 100_000.0, "rpm")
    """Smin of eqs. (6)–(7): the inner wheel's speed at the sharpest turn."""
    state4_inner_ratio: float = bounded(0.03, 0.0, 1.0)
    """State 4: speed of the slow driven wheel (A turning right, B left) as a fraction of C's.
    With B off the pivot lies at (2R − 3Rt, −√3Rt)·(1/(1)) for t = a/(a+c); this ratio puts it
    within about 1 cm of the held ball for the default geometry (docs/robot.md)."""
    state4_default_speed_rpm: float = bounded(60.0, 0.0, 100_000.0, "rpm")
    """State 4: C's speed when the command's speed is 0 (the paper gives no rate), rpm."""
    watchdog: float = bounded(0.1, 0.0, DAY_S, "s", open_low=True)
    """Simulated seconds without a valid command after which the firmware applies state 0
    (DESIGN §4: "e.g. 100 ms", five 50 Hz decisions); until then it keeps the last command
    (`robosoccer.robot.latch`)."""

    def __post_init__(self) -> None:
        check_ranges(self)
        require(
            0 < self.state2_heading_min_deg < self.state2_heading_max_deg,
            "state2 headings need 0 < min < max",
        )
        require(0 <= self.state2_pwm_min <= self.state2_pwm_max, "state2 PWMs need 0 <= min <= max")
        require(
            0 < self.state3_heading_min_deg < self.state3_heading_max_deg,
            "state3 headings need 0 < min < max",
        )
        require(self.state4_inner_ratio < 1, "state4_inner_ratio must be in [0, 1)")


@dataclass(frozen=True, slots=True)
class HandlerSpec:
    """Ball handler: two active wheels in a 14 cm mouth at the front (paper §II.C, Fig. 6–7).

    Modelled in the plane as the force the active wheels' friction puts on the ball: a
    spring–damper pulling the ball's centre to the seat between the mouth's lips, capped at the
    grip the wheels can give. While the IR sensors see the ball the wheels run slower (paper:
    to save battery) and the cap is ``hold_force``.
    """

    mouth_width: float = bounded(0.14, 0.0, 1.0, "m", open_low=True)
    """Width of the mouth between the lips, m (paper: 14 cm)."""
    mouth_depth: float = bounded(0.045, 0.0, 0.5, "m", open_low=True)
    """How far the mouth is cut behind the lips, m (room for the ball's front)."""
    reach: float = bounded(0.06, 0.0, 0.5, "m", open_low=True)
    """How far from the seat the active wheels still touch the ball (its centre), m: the 3 cm
    wheels sit just above the mouth, at 4/5 of the ball's height."""
    capture_force: float = bounded(10.0, 0.0, 1000.0, "N")
    """Largest pull while the wheels run at capture speed, N."""
    hold_force: float = bounded(5.0, 0.0, 1000.0, "N")
    """Largest pull while holding at the slower wheel speed, N."""
    stiffness: float = bounded(300.0, 0.0, 10_000.0, "N/m", open_low=True)
    """Spring rate of the pull toward the seat, N/m."""
    damping: float = bounded(12.0, 0.0, 100.0, "N·s/m")
    """Damping of the ball's motion relative to the seat, N·s/m."""
    ir_range: float = bounded(0.02, 0.0, 0.5, "m", open_low=True)
    """IR sensors see the ball when its centre is within this distance of the seat, m."""

    def __post_init__(self) -> None:
        check_ranges(self)


@dataclass(frozen=True, slots=True)
class KickerSpec:
    """Solenoid kicker behind the mouth: an impulse on a ball in the seat, then a recharge."""

    max_ball_speed: float = bounded(8.0, 0.0, 50.0, "m/s", open_low=True)
    """Ball speed at power 1, m/s (typical MSL solenoid kickers reach 8–12 m/s)."""
    recharge_time: float = bounded(1.0, 0.0, DAY_S, "s")
    """Capacitor recharge after a kick, s."""
    reach: float = bounded(0.04, 0.0, 0.5, "m", open_low=True)
    """A kick hits the ball only if its centre is within this distance of the seat, m."""

    def __post_init__(self) -> None:
        check_ranges(self)


@dataclass(frozen=True, slots=True)
class NoiseSpec:
    """Seeded randomness of the robot; ``enabled = false`` makes a run exactly repeatable.

    Static draws happen once per robot at reset (carpet and load differences), dynamic ones
    every physics step. Standard deviations are relative (fractions) unless in metres. The
    robots' manufacturing differences are `SpreadSpec`; ``enabled = false`` turns them off too.
    """

    enabled: bool = True
    wheel_friction_sigma: float = bounded(0.15, 0.0, 1.0)
    """Per-wheel spread of the friction coefficient (uneven carpet, roller wear)."""
    com_offset_sigma: float = bounded(0.005, 0.0, 0.05, "m")
    """Spread of the centre of mass from the body centre, m per axis (paper: it is off centre)."""
    slip_sigma: float = bounded(0.05, 0.0, 1.0)
    """Per-step relative jitter of each wheel's friction limit (floor texture)."""
    pwm_sigma: float = bounded(0.5, 0.0, 255.0)
    """Per-period PWM jitter of the motor driver, PWM counts."""

    def __post_init__(self) -> None:
        check_ranges(self)


@dataclass(frozen=True, slots=True)
class SpreadSpec:
    """Manufacturing spread: every robot built within the parts' tolerances, drawn once per robot.

    Each quantity is drawn uniformly within ± its tolerance (a part "within tolerance" may be
    anywhere in the band), per wheel, from the match's seeded generator, in a fixed order
    (`robosoccer.robot.spread.draw`); the draws are in the record's header. The firmware does
    not know them: its kinematics and encoder scale are the nominal ones. Off with
    ``enabled = false`` (``calibrate --ideal``) or `NoiseSpec.enabled` false.
    """

    enabled: bool = True
    motor_tolerance: float = bounded(0.05, 0.0, 0.5)
    """Relative tolerance of each motor's back-EMF constant and, drawn apart, its resistance
    (the catalogue's ±5 % on speed and current)."""
    direction_tolerance: float = bounded(0.10, 0.0, 0.5)
    """Tolerance of the relative difference a of the motors' back-EMF constant between their two
    directions: k·(1 − a/2) turning forward, k·(1 + a/2) backward (brush timing: a brushed
    motor's brushes sit a little advanced for one direction). One draw per robot, shared by its
    three motors (one production lot, one brush timing), so it turns the robot faster one way
    without pushing it sideways. No datasheet gives it for this motor, so it is fitted, and
    stated as such: at state 2's ~1 V the turn rate moves only 0.45 % per % of k, and ±10 %
    spreads 20 seeded robots' left/right difference around the paper's one robot (2.6 %;
    `calibrate` shows both)."""
    wheel_radius_tolerance: float = bounded(0.005, 0.0, 0.1)
    """Relative tolerance of each wheel's rolling radius (±0.4 mm on a 175 mm omni wheel's
    rollers and hub)."""
    mounting_tolerance_deg: float = bounded(0.5, 0.0, 10.0, "deg")
    """Tolerance of each wheel's mounting: its drive direction turned and its contact moved by
    up to this angle about the body centre, deg."""
    encoder_phase: bool = True
    """Each encoder starts at a random phase within one count (where its first edge falls); its
    counts per turn are exact (a pulse disc and a gear train have no tolerance on them)."""

    def __post_init__(self) -> None:
        check_ranges(self)


@dataclass(frozen=True, slots=True)
class RobotSpec:
    """The whole robot; the defaults are the paper's robot.

    Shape: a disc of ``radius`` with a flat front at ``front_x`` in which the handler's mouth is
    cut. A ball seated in the mouth touches both lips, so its centre sits at
    ``front_x + sqrt(r_ball² − (w/2)²)`` ahead of the body centre (`seat_x`).
    """

    mass: float = bounded(21.0, 1.0, 200.0, "kg")
    """Total mass, kg (Table 1)."""
    inertia: float = bounded(0.70, 0.001, 100.0, "kg·m²")
    """Yaw moment of inertia about the centre of mass, kg·m²: a 21 kg disc of radius 0.255 m has
    0.68; the heavy motors and battery sit out near the wheels."""
    radius: float = bounded(0.255, 0.05, 1.0, "m")
    """Footprint radius, m (Table 1: 0.51 m across)."""
    front_x: float = bounded(0.245, 0.0, 1.0, "m", open_low=True)
    """Distance of the flat front (the lips of the mouth) from the centre, m."""
    com_offset: tuple[float, float] = bounded((0.0, 0.0), -1.0, 1.0, "m")
    """Centre of mass in the body frame, m; noise adds a per-robot draw to it."""
    motor: MotorSpec = field(default_factory=MotorSpec)
    wheel: WheelSpec = field(default_factory=WheelSpec)
    encoder: EncoderSpec = field(default_factory=EncoderSpec)
    pid: PidSpec = field(default_factory=PidSpec)
    motion: MotionSpec = field(default_factory=MotionSpec)
    handler: HandlerSpec = field(default_factory=HandlerSpec)
    kicker: KickerSpec = field(default_factory=KickerSpec)
    noise: NoiseSpec = field(default_factory=NoiseSpec)
    battery: BatterySpec = field(default_factory=BatterySpec)
    spread: SpreadSpec = field(default_factory=SpreadSpec)

    def __post_init__(self) -> None:
        check_ranges(self)
        require(
            self.handler.mouth_width / 2 < self.front_x < self.radius,
            "front_x must lie between half the mouth width and the radius",
        )
        require(
            self.wheel.placement_radius + 0.02 < self.radius,
            "wheels must sit inside the footprint",
        )
        require(
            math.hypot(*self.com_offset) < self.wheel.placement_radius / 2,
            "com_offset must stay well inside the wheel triangle",
        )

    def seat_x(self, ball_radius: float) -> float:
        """Body-frame x of a held ball's centre, m (ball touching both lips)."""
        half = self.handler.mouth_width / 2
        require(ball_radius > half, "ball must be wider than the mouth")
        return self.front_x + math.sqrt(ball_radius**2 - half**2)
