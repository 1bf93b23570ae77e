"""`robosoccer calibrate`: the paper's experiments re-run in simulation, paper vs simulation.

Each experiment is run the way the paper describes it (same speeds, distances, repetitions),
on the drills API, and judged against the acceptance tolerance. Nothing here feeds back into
the model: the numbers come from `RobotSpec` and the physics. Experiments that repeat runs
execute them side by side in one batch (`robosoccer.drills.run_batch`).

Paper references: §III.A (PID), §III.B.1–5 (states 0–4), §III.C (dribbling), Table 2.

The battery: the paper gives no charge for its runs, so every experiment starts with the pack at
the charge whose rest voltage is the motors' rated 24 V (`paper_conditions`); a full pack (25.2 V)
turns state 2 about 5 % faster, a low one slower. The manufacturing spread (`SpreadSpec`) is on
as in matches: each drill of a batch is another robot; ``ideal`` (``calibrate --ideal``) builds
every robot exactly to the drawing.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from robosoccer.ball import BallSpec
from robosoccer.command import Command
from robosoccer.drills import Drill, DrillView, Step, Trajectory, run_batch
from robosoccer.rates import RatesSpec
from robosoccer.robot.spec import RobotSpec
from robosoccer.simulation import RobotPlacement, Simulation
from robosoccer.units import RAD_TO_DEG, RPM_TO_RAD_S

TABLE2_RIGHT_S = {30: 8.46, 60: 5.96, 90: 4.70, 120: 3.84, 150: 3.32, 180: 2.84}
"""Paper Table 2: average time of one full right (clockwise) rotation per heading, s."""
TABLE2_LEFT_S = {30: 8.24, 60: 5.98, 90: 4.78, 120: 3.96, 150: 3.36, 180: 2.92}
"""Paper Table 2: the same for left (counter-clockwise) rotations, s."""
GAME_SPEED_RPM = 220.0
"""Speed parameter the paper's game algorithm uses (§III.B.2, §III.C)."""
STATE1_HEADINGS_DEG = (0, 45, 90, 135, 180, 225, 270, 315)
"""Headings of the paper's Fig. 9–10."""
STATE1_DISTANCE = 3.0
"""Length of each state 1 run, m (paper: about 3 m)."""
STATE3_AHEAD = (0.15, 0.30, 0.50, 1.00, 1.50, 2.00, 3.00)
"""Ball distances in front of the robot's front for the state 3 test, m (paper: 15–300 cm)."""
STATE3_ASIDE = (0.05, 0.18)
"""Ball offsets to the side of the front's centre, m (paper: 5 and 18 cm)."""
SPREAD_ROBOTS = 20
"""Seeded robots whose left/right state 2 difference `left_right_spread` measures."""
LEFT_RIGHT_HEADING = 30
"""Heading of that test, deg: the paper's largest left/right difference (8.46 vs 8.24 s)."""


@dataclass(frozen=True, slots=True)
class Result:
    """One row of the calibration table."""

    name: str
    paper: float
    sim: float
    unit: str
    tolerance: str
    ok: bool
    note: str = ""


def _ratio_ok(sim: float, paper: float, fraction: float) -> bool:
    return abs(sim - paper) <= fraction * abs(paper)


# -- state 1 and state 0: speed, stop -----------------------------------------------------


def max_speed_and_stop(spec: RobotSpec, seed: int, runs: int = 5) -> list[Result]:
    """State 1 at speed 350 heading 0 until steady, then state 0 (paper §III.B.1–2).

    Max speed: mean chassis speed over the last second at 350 rpm. Stop: time from the state 0
    command until every wheel's encoder has read 0 rpm (what the paper's Arduino measured); the
    chassis, which may still slide, is reported beside it. Floor overshoot: the chassis's peak
    speed while cruising over the commanded 3.2 m/s (350 rpm at the rim), less 1, mean of the
    runs (each a robot of its own spread; the paper reports no overshoot); the worst run, the
    wheels' peak true speed over their set point, and the same drill with the plain PID
    (`PidSpec.feedforward` 0) are in its note.
    """
    cruise, stop = 5.0, 3.0
    drill = Drill((Step(Command(1, 0.0, 350.0), cruise), Step(Command(0), stop)))
    trajs = run_batch([drill] * runs, spec, seed)
    plain_spec = dataclasses.replace(spec, pid=dataclasses.replace(spec.pid, feedforward=0.0))
    plain = _floor_peaks(run_batch([drill], plain_spec, seed)[0], cruise, spec)
    speeds, wheel_stops, chassis_stops, overshoots, wheel_peaks = [], [], [], [], []
    for traj in trajs:
        cruising = (traj.t > cruise - 1.0) & (traj.t <= cruise)
        speeds.append(float(np.mean(np.hypot(traj.velocity[cruising, 0], traj.velocity[cruising, 1]))))
        chassis, wheel = _floor_peaks(traj, cruise, spec)
        overshoots.append(chassis)
        wheel_peaks.append(wheel)
        after = traj.t > cruise
        t_after = traj.t[after] - cruise
        stopped = traj.measured_rpm[after] == 0.0
        firsts = [float(t_after[np.argmax(col)]) if col.any() else math.inf for col in stopped.T]
        wheel_stops.append(max(firsts))
        speed = np.hypot(traj.velocity[after, 0], traj.velocity[after, 1])
        still = speed < 0.01
        chassis_stops.append(float(t_after[np.argmax(still)]) if still.any() else math.inf)
    v = float(np.mean(speeds))
    ws = float(np.mean(wheel_stops))
    cs = float(np.mean(chassis_stops))
    g_bound = 3.2 / (0.577 * spec.wheel.friction_coefficient * 9.81)
    overshoot = float(np.mean(overshoots))
    return [
        Result("max_speed", 3.2, v, "m/s", "±5 %", _ratio_ok(v, 3.2, 0.05)),
        Result(
            "floor_overshoot", 0.0, overshoot, "fraction", "< 0.02", overshoot < 0.02,
            f"state 1 at 350 rpm on the floor under the ramp, mean of {runs} runs (worst "
            f"{max(overshoots):+.1%}); wheels peak {max(wheel_peaks):+.1%} over their set point; the plain PID "
            f"(no ramp feed-forward): chassis {plain[0]:+.1%}, wheels {plain[1]:+.1%}",
        ),
        Result(
            "stop_time",
            0.26,
            ws,
            "s",
            "±25 %",
            _ratio_ok(ws, 0.26, 0.25),
            f"wheels at 0 rpm (encoders); chassis stops after {cs:.2f} s — three omni wheels brake at "
            f"most ~0.58·μ·g, so a 0.26 s chassis stop from 3.2 m/s is out of reach of plausible "
            f"physics (needs μ ≈ 2.2; ≥ {g_bound:.2f} s at μ = {spec.wheel.friction_coefficient:g})",
        ),
    ]


def floor_overshoot_of(spec: RobotSpec, seed: int, runs: int = 5) -> float:
    """The ``floor_overshoot`` row's figure alone: mean over ``runs`` robots of the chassis's
    peak speed over the commanded 3.2 m/s in state 1 at 350 rpm on the floor, less 1."""
    cruise = 3.0
    trajs = run_batch([Drill((Step(Command(1, 0.0, 350.0), cruise),))] * runs, spec, seed)
    return float(np.mean([_floor_peaks(traj, cruise, spec)[0] for traj in trajs]))


def _floor_peaks(traj: Trajectory, cruise: float, spec: RobotSpec) -> tuple[float, float]:
    """While cruising in state 1 at 350 rpm heading 0: (chassis peak speed over the commanded
    rim speed, largest true speed of the driven wheels A and B over their set point
    350·cos 30° rpm), each less 1."""
    cruising = traj.t <= cruise
    speed = np.hypot(traj.velocity[cruising, 0], traj.velocity[cruising, 1])
    commanded = 350.0 * RPM_TO_RAD_S * spec.wheel.radius
    wheel = float(np.max(np.abs(traj.wheel_rpm[cruising, :2]))) / (350.0 * math.cos(math.pi / 6)) - 1.0
    return float(np.max(speed)) / commanded - 1.0, wheel


class _RunTo:
    """Drill controller: state 1 at ``heading`` until ``distance`` m travelled, then state 0."""

    def __init__(self, heading_deg: float, speed_rpm: float, distance: float) -> None:
        self.command = Command(1, heading_deg, speed_rpm)
        self.distance = distance
        self.done = False

    def __call__(self, view: DrillView) -> Command:
        if not self.done and math.hypot(view.pose[0], view.pose[1]) >= self.distance:
            self.done = True
        return Command(0) if self.done else self.command


def state1_errors(spec: RobotSpec, seed: int, runs: int = 10) -> list[Result]:
    """State 1 at 220 rpm over about 3 m, 10 runs per heading of Fig. 9–10 (paper §III.B.2).

    Read where the robot crosses the 3 m mark: movement-direction error is the angle between
    the commanded direction and the start-to-mark displacement, facing error the change of
    facing since the start. The robot then stops in state 0; how much more it turns while it
    skids to rest is reported in the note (the paper blames part of its facing error on it).
    """
    drills, headings = [], []
    for heading in STATE1_HEADINGS_DEG:
        for _ in range(runs):
            drills.append(Drill((Step(_RunTo(heading, GAME_SPEED_RPM, STATE1_DISTANCE), 4.5),)))
            headings.append(heading)
    trajs = run_batch(drills, spec, seed)
    direction, facing, settle = [], [], []
    for heading, traj in zip(headings, trajs, strict=True):
        travelled = np.hypot(traj.pose[:, 0], traj.pose[:, 1])
        k = int(np.argmax(travelled >= STATE1_DISTANCE)) if np.any(travelled >= STATE1_DISTANCE) else -1
        x, y, angle = traj.pose[k]
        moved = math.degrees(math.atan2(y, x))
        direction.append(abs((moved - heading + 180.0) % 360.0 - 180.0))
        facing.append(abs(angle * RAD_TO_DEG))
        settle.append(abs((traj.pose[-1, 2] - angle) * RAD_TO_DEG))
    d, f = float(np.mean(direction)), float(np.mean(facing))
    noisy = spec.noise.enabled

    def judge(sim: float, paper: float) -> bool:
        return paper / 2 <= sim <= paper * 2 if noisy else sim < 1.0

    tol = "½×..2× (noise on)" if noisy else "< 1° (noise off)"
    note = f"at the 3 m mark; the stop turns it {np.mean(settle):.1f}° more on average"
    return [
        Result("state1_direction_error", 4.3, d, "deg", tol, judge(d, 4.3)),
        Result("state1_facing_error", 4.8, f, "deg", tol, judge(f, 4.8), note),
    ]


# -- state 2: rotation in place ---------------------------------------------------------


def state2_rotation(spec: RobotSpec, seed: int, runs: int = 5) -> list[Result]:
    """One full rotation in state 2 per heading and direction, 5 runs each (Table 2).

    Time: from the command until the facing has turned 360° (stopwatch style, spin-up
    included). Pivot drift: largest distance of the body centre from its start during the turn.
    """
    cases = [(side, h) for side in ("right", "left") for h in TABLE2_RIGHT_S]
    drills = []
    for side, h in cases:
        heading = float(h) if side == "right" else -float(h)
        for _ in range(runs):
            drills.append(Drill((Step(Command(2, heading, 0.0), 12.0),)))
    trajs = run_batch(drills, spec, seed)
    results, drifts = [], []
    for c, (side, h) in enumerate(cases):
        times = []
        for traj in trajs[c * runs : (c + 1) * runs]:
            turned = np.abs(traj.pose[:, 2])
            done = turned >= 2 * math.pi
            if not done.any():
                times.append(math.inf)
                continue
            k = int(np.argmax(done))
            times.append(float(traj.t[k]))
            drifts.append(float(np.max(np.hypot(traj.pose[: k + 1, 0], traj.pose[: k + 1, 1]))))
        paper = (TABLE2_RIGHT_S if side == "right" else TABLE2_LEFT_S)[h]
        mean = float(np.mean(times))
        results.append(Result(f"state2_rotation_{side}_{h}", paper, mean, "s", "±10 %", _ratio_ok(mean, paper, 0.10)))
    drift = max(drifts) if drifts else math.inf
    results.append(Result("state2_pivot_drift", 0.0, drift, "m", "< 0.02 m", drift < 0.02, "largest over all runs"))
    return results


def _turn_time(traj: Trajectory, start: float) -> float:
    """Seconds from ``start`` until the facing has turned 360° from where it was then."""
    after = traj.t > start
    k0 = int(np.argmax(after))
    base = traj.pose[max(k0 - 1, 0), 2]
    done = np.abs(traj.pose[after, 2] - base) >= 2 * math.pi
    return float(traj.t[after][np.argmax(done)] - start) if done.any() else math.inf


def left_right_spread(spec: RobotSpec, seed: int, robots: int = SPREAD_ROBOTS) -> list[Result]:
    """The paper's left/right difference of state 2 beside the manufacturing spread's (Table 2).

    Each of ``robots`` seeded robots (one per drill, so one draw of `SpreadSpec` each) turns
    once right and once left at heading 30, with a stop between; its difference is
    |right − left| / mean. Reported: the root mean square over the robots, judged against the
    paper's one robot (8.46 vs 8.24 s: 2.6 %) within ½×..2× (identical robots, ``--ideal``:
    below 1 %, the per-step noise only).
    """
    h = float(LEFT_RIGHT_HEADING)
    turn = 10.0
    drill = Drill((Step(Command(2, h, 0.0), turn), Step(Command(0), 1.5), Step(Command(2, -h, 0.0), turn)))
    trajs = run_batch([drill] * robots, spec, seed)
    differences = []
    for traj in trajs:
        right, left = _turn_time(traj, 0.0), _turn_time(traj, turn + 1.5)
        differences.append(abs(right - left) / (0.5 * (right + left)))
    rms = float(np.sqrt(np.mean(np.square(differences))))
    right_s, left_s = TABLE2_RIGHT_S[LEFT_RIGHT_HEADING], TABLE2_LEFT_S[LEFT_RIGHT_HEADING]
    paper = abs(right_s - left_s) / (0.5 * (right_s + left_s))
    spread = spec.spread.enabled and spec.noise.enabled
    ok = paper / 2 <= rms <= paper * 2 if spread else rms < 0.01
    tolerance = "½×..2× (spread on)" if spread else "< 0.01 (spread off)"
    note = (
        f"|right − left| / mean at {LEFT_RIGHT_HEADING}°, rms of {robots} seeded robots (median "
        f"{np.median(differences):.3f}, largest {max(differences):.3f}); paper: one robot, {right_s} vs {left_s} s"
    )
    return [Result("state2_left_right_spread", paper, rms, "fraction", tolerance, ok, note)]


# -- state 3: chase and catch -----------------------------------------------------------


CHASE_SPEED_RPM = 150.0
"""Speed of the state 3 chase test, rpm (the paper gives none)."""
CHASE_GAIN = 2.5
"""Turn per degree of ball bearing in the chase test (the paper gives no steering law)."""


class _Chase:
    """Drill controller: the paper's chase in state 3, steering by the camera's pan angle.

    The main controller sets the turn to ``CHASE_GAIN`` × the ball's bearing seen from the
    camera head on the robot's centre (§II.A: the pan value is a parameter of the game
    algorithm), clipped to ±90°, at a fixed speed with the handler on; once the IR sensors see
    the ball it stops in state 0 with the handler on.
    """

    def __init__(self, speed_rpm: float, gain: float = CHASE_GAIN) -> None:
        self.speed = speed_rpm
        self.gain = gain

    def __call__(self, view: DrillView) -> Command:
        if view.has_ball or view.ball is None:
            return Command(0, handler=True)
        bx, by = view.ball
        bearing = math.degrees(math.atan2(by, bx))
        turn = max(-90.0, min(90.0, -self.gain * bearing))  # ball to the left → turn left (H < 0)
        return Command(3, turn, self.speed, handler=True)


def _body_frame_ball(traj: Trajectory) -> tuple[np.ndarray, np.ndarray]:
    c, s = np.cos(traj.pose[:, 2]), np.sin(traj.pose[:, 2])
    rel = traj.ball - traj.pose[:, :2]
    return c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]


def _clean_catch(traj: Trajectory, spec: RobotSpec, ball: BallSpec) -> bool:
    """Caught, and the ball never touched the robot's front outside the mouth before that.

    The paper's one failure is a ball that "hit the front side of the robot, which is not part
    of the ball-handling system"; a touch is the ball's centre within its radius (+3 mm for
    the chassis polygon) of the footprint while not between the lips.
    """
    bx, by = _body_frame_ball(traj)
    first = int(np.argmax(traj.ir)) if traj.ir.any() else len(traj.t)
    touching = (np.hypot(bx, by) < spec.radius + ball.radius + 0.003) & (np.abs(by) >= spec.handler.mouth_width / 2)
    return bool(traj.ir[-1]) and not bool(touching[:first].any())


def state3_catch(spec: RobotSpec, seed: int, ball_spec: BallSpec | None = None) -> list[Result]:
    """State 3 chase and catch, ball 5 or 18 cm to either side, 15–300 cm ahead (§III.B.4).

    "Ahead" is from the robot's front (the lips) to the ball's centre; "aside" from the
    front's centre line. Success: a clean catch (`_clean_catch`) within the time limit.
    """
    ball = ball_spec or BallSpec()
    cases, drills = [], []
    for ahead in STATE3_AHEAD:
        for aside in STATE3_ASIDE:
            for sign in (1.0, -1.0):
                cases.append((ahead, aside))
                drills.append(
                    Drill(
                        (Step(_Chase(CHASE_SPEED_RPM), ahead / 1.0 + 3.0),),
                        ball=(spec.front_x + ahead, sign * aside),
                    )
                )
    trajs = run_batch(drills, spec, seed, ball_spec=ball)
    caught_far, caught_close_wide = [], []
    for (ahead, aside), traj in zip(cases, trajs, strict=True):
        caught = _clean_catch(traj, spec, ball)
        if ahead <= 0.15 and aside >= 0.18:
            caught_close_wide.append(caught)
        else:
            caught_far.append(caught)
    far = float(np.mean(caught_far))
    close = float(np.mean(caught_close_wide))
    return [
        Result("state3_catch_rate", 1.0, far, "fraction", "= 1", far == 1.0, f"{len(caught_far)} runs"),
        Result(
            "state3_catch_close_wide",
            0.0,
            close,
            "fraction",
            "= 0",
            close == 0.0,
            "ball 15 cm ahead, 18 cm aside: hits the front beside the mouth",
        ),
    ]


# -- state 4 and dribbling: the ball in the handler --------------------------------------


def _seated(spec: RobotSpec, ball: BallSpec) -> tuple[float, float]:
    """Body-frame spot of a ball held in the handler."""
    return (spec.seat_x(ball.radius), 0.0)


def state4_shift(spec: RobotSpec, seed: int, runs: int = 10, ball_spec: BallSpec | None = None) -> list[Result]:
    """State 4, 5 s rotation about the held ball, 10 runs each way (§III.B.5).

    Shift: largest distance of the ball centre from where it started, during and after the
    rotation; the paper's ball stayed inside a 15 cm circle (7.5 cm radius).
    """
    ball = ball_spec or BallSpec()
    drills = []
    for heading in (1.0, -1.0):
        for _ in range(runs):
            drills.append(
                Drill(
                    (
                        Step(Command(0, handler=True), 0.5),
                        Step(Command(4, heading, 0.0), 5.0),
                        Step(Command(0, handler=True), 1.0),
                    ),
                    ball=_seated(spec, ball),
                )
            )
    trajs = run_batch(drills, spec, seed, ball_spec=ball)
    shifts = []
    for traj in trajs:
        start = traj.ball[np.searchsorted(traj.t, 0.5)]
        shifts.append(float(np.max(np.hypot(*(traj.ball[traj.t >= 0.5] - start).T))))
    worst = max(shifts)
    inside = sum(s < 0.075 for s in shifts)
    turned = float(np.mean([abs(t.pose[-1, 2]) for t in trajs]) * RAD_TO_DEG)
    return [
        Result(
            "state4_ball_shift",
            0.075,
            worst,
            "m",
            "< 0.075 m in every run",
            inside == len(shifts),
            f"{inside}/{len(shifts)} runs inside; robot turned {turned:.0f}° on average",
        )
    ]


def dribble(spec: RobotSpec, seed: int, runs: int = 10, ball_spec: BallSpec | None = None) -> list[Result]:
    """Dribble at 220 rpm: forward in state 3 heading 0, backward in state 1 heading 180 (§III.C).

    Each run: hold the ball, drive 2.5 s, stop (state 0, handler on) for 1.5 s. Kept if the IR
    sensors see the ball at the end and the ball never left the mouth's reach.
    """
    ball = ball_spec or BallSpec()
    hold = Step(Command(0, handler=True), 0.5)
    stop = Step(Command(0, handler=True), 1.5)
    forward = Drill((hold, Step(Command(3, 0.0, GAME_SPEED_RPM, handler=True), 2.5), stop), ball=_seated(spec, ball))
    backward = Drill((hold, Step(Command(1, 180.0, GAME_SPEED_RPM, handler=True), 2.5), stop), ball=_seated(spec, ball))
    trajs = run_batch([forward] * runs + [backward] * runs, spec, seed, ball_spec=ball)
    seat = spec.seat_x(ball.radius)

    def kept(traj: Trajectory) -> bool:
        c, s = np.cos(traj.pose[:, 2]), np.sin(traj.pose[:, 2])
        rel = traj.ball - traj.pose[:, :2]
        along = c * rel[:, 0] + s * rel[:, 1] - seat
        across = -s * rel[:, 0] + c * rel[:, 1]
        return bool(traj.ir[-1]) and bool(np.all(np.hypot(along, across) < spec.handler.reach))

    fwd = float(np.mean([kept(t) for t in trajs[:runs]]))
    bwd = float(np.mean([kept(t) for t in trajs[runs:]]))
    return [
        Result("dribble_forward", 1.0, fwd, "fraction", "10/10", fwd == 1.0),
        Result("dribble_backward", 1.0, bwd, "fraction", "10/10", bwd == 1.0),
    ]


# -- PID --------------------------------------------------------------------------------


def pid_overshoot(spec: RobotSpec, seed: int) -> list[Result]:
    """Step response of the wheel PID with the paper's gains (§III.A, Fig. 8).

    The set points step straight from 0 to 220 rpm (the motion controller's ramp bypassed, as
    a PID is tuned), with the robot on a stand as wheel PIDs are tuned. Overshoot of the true
    wheel speed past the set point, worst of the three wheels.
    """
    rates = RatesSpec()
    sim = Simulation(spec, [RobotPlacement(0.0, 0.0)], np.random.default_rng(seed), on_stand=[True])
    sim.set_wheel_setpoints(0, (GAME_SPEED_RPM, GAME_SPEED_RPM, GAME_SPEED_RPM))
    speeds, times = [], []
    for _ in range(2 * rates.control_hz):
        sim.step_control()
        speeds.append(sim.wheel_rpm()[0].copy())
        times.append(sim.time)
    speed = np.asarray(speeds)
    overshoot = max(0.0, float(np.max(speed)) / GAME_SPEED_RPM - 1.0)
    risen = np.all(speed >= 0.9 * GAME_SPEED_RPM, axis=1)
    rise = times[int(np.argmax(risen))] if risen.any() else math.inf
    return [
        Result(
            "pid_overshoot", 0.0, overshoot, "fraction", "< 0.02", overshoot < 0.02,
            f"wheels on a stand, set point step 0→220 rpm, 90 % rise in {rise:.2f} s",
        )
    ]


EXPERIMENTS: tuple[Callable[[RobotSpec, int], list[Result]], ...] = (
    max_speed_and_stop,
    state1_errors,
    state2_rotation,
    left_right_spread,
    state3_catch,
    state4_shift,
    dribble,
    pid_overshoot,
)


def paper_conditions(spec: RobotSpec, *, ideal: bool = False) -> RobotSpec:
    """``spec`` as the experiments run it: the battery starting at the charge whose rest voltage
    is the motors' rated voltage (the paper gives none; `BatterySpec.level_at`), and with
    ``ideal`` no manufacturing spread."""
    battery = dataclasses.replace(spec.battery, initial_level=spec.battery.level_at(spec.motor.rated_voltage))
    spread = dataclasses.replace(spec.spread, enabled=spec.spread.enabled and not ideal)
    return dataclasses.replace(spec, battery=battery, spread=spread)


def calibrate(spec: RobotSpec | None = None, seed: int = 0, *, ideal: bool = False) -> Iterator[Result]:
    """Run every experiment on ``spec`` under `paper_conditions`; yields the rows of the table in order."""
    spec = paper_conditions(spec or RobotSpec(), ideal=ideal)
    for index, experiment in enumerate(EXPERIMENTS):
        yield from experiment(spec, seed + index)
