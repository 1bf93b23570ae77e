"""`Match`: robots of two teams on a pitch under a referee — the game loop, without any API.

One decision period (1 / decision_hz) runs these named phases in order:

    sense     ground truth → each robot's `Sense` (team frame, ideal or realistic)
    decide    every main controller's answer: a `Command`, a `Fault` (the strategy raised,
              returned garbage, ran over its budget, its worker died: a ``strategy_fault``
              event, the match goes on) or None (nothing came) — the runner's job
              (`robosoccer.runner`), not the match's
    latch     every command is re-checked (a forged one becomes an ``invalid_command`` fault);
              a fault idles its robot at once (state 0); after nothing, each motion layer keeps
              its last valid command, and a robot without one for `MotionSpec.watchdog` s gets
              state 0 (`robosoccer.robot.latch`)
    hold      while the referee stops play every robot is sent state 0
    act       the commands go to the motion layers; `Simulation.step_decision` runs the
              control periods and physics substeps
    referee   the referee sees a snapshot and emits events; one pure function moves the state
    restart   a new stoppage places the ball and every robot legally for the restart

`apply` runs latch to restart. The match knows nothing of zenoh or PettingZoo:
`robosoccer.transport` and `robosoccer.env` drive `observe` / `apply` themselves, every one with
the same kind of list, so the same answers give the same record. All randomness comes from one
seeded generator per match, split once into independent streams (robots' motion layers,
perception, strategies, the scene's `Initializer`). Where everything starts is injected: a
`robosoccer.scene.Initializer` (default: the kick-off placement), and `place` moves a running
match to a `Scene`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from referee import Referee
from robosoccer.command import STOP, Command
from robosoccer.fault import INVALID_COMMAND, MAX_DETAIL, STRATEGY_ERROR, TIMEOUT, Fault
from robosoccer.game import (
    Event,
    EventKind,
    GameState,
    PlayMode,
    Snapshot,
    Team,
    attack_direction,
    fast,
    to_team_frame,
)
from robosoccer.match_config import MatchConfig
from robosoccer.pitch import wall_segments
from robosoccer.scenario import ScenarioInitializer
from robosoccer.scene import Initializer, KickOffInitializer, RobotPose, Scene
from robosoccer.sense import MatchInfo, RefereeView, Sense
from robosoccer.sensing import PERCEPTIONS, Perception
from robosoccer.simulation import RobotPlacement, Simulation
from robosoccer.view import RobotFrame, WorldView


def command_fields(command: Command) -> tuple[float, float, float, float, float]:
    """A command as five numbers (records, viewers): state, heading, speed, handler, kick."""
    return (float(command.state), command.heading_deg, command.speed_rpm, 1.0 if command.handler else 0.0, command.kick)

QUIET_EVENTS = frozenset({"touch"})
"""Event kinds too frequent to show as the referee's last call."""
TOUCH_MARGIN = 0.02
"""A robot touches the ball when the ball's centre is within robot radius + ball radius + this, m."""

_MODE_NAMES: dict[PlayMode, str] = {mode: mode.value for mode in PlayMode}
"""Each play mode's name (its ``value``), looked up without the enum's ``value`` property."""
_CYAN, _MAGENTA = Team.CYAN.value, Team.MAGENTA.value
"""The teams' names, as `Sense` consumers key them."""
_referee_view = fast.new_referee_view
_robot_view = fast.new_robot_view
_snapshot = fast.new_snapshot


@dataclass(frozen=True, slots=True)
class RobotId:
    """A robot's identity: its team and number (0 is the goalkeeper)."""

    team: Team
    number: int

    def key(self) -> str:
        return f"{self.team.value}_{self.number}"


@dataclass(slots=True)
class Counters:
    """What went wrong with main controllers during a match (all integers)."""

    strategy_errors: int = 0
    invalid_commands: int = 0
    timeouts: int = 0
    held_by_referee: int = 0
    per_robot_errors: dict[str, int] = field(default_factory=dict)
    faults: dict[str, dict[str, int]] = field(default_factory=dict)
    """Per team name, per fault kind: the decisions that ended in that fault."""


def default_initializer(config: MatchConfig) -> Initializer:
    """Where a match of ``config`` starts unless told: its scenario's draw, else the kick-off."""
    if config.scenario.enabled:
        seat_x = config.robot.seat_x(config.ball.radius)
        return ScenarioInitializer(config.scenario, config.pitch_spec().length, seat_x)
    return KickOffInitializer()


class Match:
    """A match between two teams; stepped one decision period at a time.

    ``initializer`` makes the scene it starts from (`robosoccer.scene`; default: the match
    file's scenario, `robosoccer.scenario.ScenarioInitializer`, if it has one, else
    `KickOffInitializer`, the opening kick-off), called once here with the referee and the
    match's own seeded scene generator.
    """

    def __init__(self, config: MatchConfig, seed: int, initializer: Initializer | None = None) -> None:
        self.config = config
        self.seed = seed
        self.pitch = config.pitch_spec()
        self.rules = config.rules
        self.robots: list[RobotId] = [
            RobotId(team, n) for team in (Team.CYAN, Team.MAGENTA) for n in range(config.players)
        ]
        streams = np.random.SeedSequence(seed).spawn(4)  # children 0-2 as with spawn(3): same draws
        self._sim_rng = np.random.default_rng(streams[0])
        self._sense_rng = np.random.default_rng(streams[1])
        self._strategy_streams = streams[2].spawn(len(self.robots))
        self.referee = Referee(
            self.pitch, self.rules, {Team.CYAN: config.players, Team.MAGENTA: config.players}, bodies=config.bodies()
        )
        self.initializer: Initializer = initializer or default_initializer(config)
        scene = self.initializer(self.referee, np.random.default_rng(streams[3]))
        poses = self._poses(scene)
        self.state: GameState = self.referee.reset(scene.state)
        layout = wall_segments(self.pitch)
        self.sim = Simulation(
            config.robot,
            [RobotPlacement(p.x, p.y, p.angle) for p in poses],
            self._sim_rng,
            ball_spec=config.ball,
            balls=[scene.ball],
            rates=config.rates,
            walls=layout.segments,
            posts=[(p.x, p.y, p.radius) for p in layout.posts],
        )
        self.perception = Perception(
            PERCEPTIONS[config.perception], config.robot.radius, self._sense_rng, len(self.robots)
        )
        self.decisions = 0
        self.events: list[Event] = []
        self.counters = Counters()
        self.applied: list[Command] = [STOP] * len(self.robots)
        self.latch = self.sim.layers.latch
        """Every motion layer's command latch and watchdog (phase *latch*; the bank's own)."""
        self._faults: list[Fault | None] = [None] * len(self.robots)
        """Each robot's fault of the previous decision (None: it had none)."""
        self._dt = 1.0 / config.rates.decision_hz
        self.snapshot: Snapshot = self._snapshot()
        """The world the referee saw at the end of the last decision (at the start: now)."""

    # -- facts ----------------------------------------------------------------------------

    @property
    def time(self) -> float:
        """Simulated seconds since kick-off."""
        return self.decisions * self._dt

    @property
    def done(self) -> bool:
        return self.state.mode == PlayMode.FULL_TIME

    def info(self, robot: RobotId) -> MatchInfo:
        """The static `MatchInfo` for a robot's main controller."""
        pitch = self.pitch
        spec = self.config.robot
        return MatchInfo(
            team=robot.team.value,
            number=robot.number,
            team_size=self.config.players,
            pitch_length=pitch.length,
            pitch_width=pitch.width,
            goal_width=pitch.goal_width,
            penalty_area_depth=pitch.penalty_area_length,
            penalty_area_width=pitch.penalty_area_width,
            decision_hz=self.config.rates.decision_hz,
            robot_radius=spec.radius,
            seat_x=spec.seat_x(self.config.ball.radius),
            ball_radius=self.config.ball.radius,
            wheel_radius=spec.wheel.radius,
        )

    def strategy_rng(self, robot_index: int) -> np.random.Generator:
        """The seeded generator for robot ``robot_index``'s main controller."""
        return np.random.default_rng(self._strategy_streams[robot_index])

    def view(self) -> WorldView:
        """The scene now, for viewers (world frame)."""
        sim = self.sim
        rpm = sim.wheel_rpm()
        robots = tuple(
            RobotFrame(
                team=r.team.value,
                number=r.number,
                x=float(sim.pose[i, 0]),
                y=float(sim.pose[i, 1]),
                angle=float(sim.pose[i, 2]),
                state=self.applied[i].state,
                has_ball=bool(sim.ir[i]),
                command=command_fields(self.applied[i]),
                wheel_rpm=(float(rpm[i, 0]), float(rpm[i, 1]), float(rpm[i, 2])),
                battery_level=float(sim.battery_level[i]),
            )
            for i, r in enumerate(self.robots)
        )
        last = next((e.kind for e in reversed(self.events) if e.kind not in QUIET_EVENTS), "")
        return WorldView(
            t=self.time,
            robots=robots,
            ball_x=float(sim.ball_position[0, 0]),
            ball_y=float(sim.ball_position[0, 1]),
            score=self.state.score,
            mode=self.state.mode.value,
            clock=self.state.clock,
            half=self.state.half,
            last_call=str(last),
        )

    # -- phases ---------------------------------------------------------------------------

    def observe(self) -> list[Sense]:
        """Phase *sense*: one `Sense` per robot, in `robots` order."""
        sim = self.sim
        forward = self._attacks_positive_x[self.state.half]
        bx, by = sim.ball_position[0].tolist()
        return self.perception.sense(
            self.time,
            self._sense_ids,
            sim.pose.tolist(),
            sim.ir.tolist(),
            (bx, by),
            attacks_positive_x=forward,
            referee=self._referee_views(forward[_CYAN]),
            battery=sim.battery_level.tolist(),
        )

    @cached_property
    def _attacks_positive_x(self) -> dict[int, dict[str, bool]]:
        """Per half (1, 2): per team name, whether the team attacks +x (`attack_direction`)."""
        return {half: {team.value: attack_direction(team, half) > 0 for team in Team} for half in (1, 2)}

    @cached_property
    def _sense_ids(self) -> tuple[tuple[str, int], ...]:
        """Each robot's (team name, number) in `robots` order: who is who for sensing."""
        return tuple((r.team.value, r.number) for r in self.robots)

    def apply(self, commands: Sequence[Command | Fault | None]) -> list[Event]:
        """Phases *latch*, *hold*, *act*, *referee* and *restart* for one decision period.

        ``commands`` has one entry per robot (`robots` order): its `Command`, a `Fault` or None
        (nothing came). The latch re-checks every command first (`CommandLatch.screen`: a
        forged one becomes an ``invalid_command`` fault). A fault is counted and idles the
        robot (state 0); a ``strategy_fault`` event (detail ``"<kind>: <detail>"``) is written
        when a robot's run of identical faults begins, so a dead or hung worker, faulting every
        decision, writes one event. After None the latch keeps the last valid command until the
        watchdog trips (then state 0 and a ``watchdog`` event). Returns the referee's events
        of this period.
        """
        commands = self.latch.screen(commands)
        previous = self._faults
        for i, command in enumerate(commands):
            if isinstance(command, Fault):
                self._fault(i, command, previous[i])
                previous[i] = command
            elif previous[i] is not None:
                previous[i] = None
        t = self.time
        latched, tripped = self.latch.select(t, commands)
        for i in tripped:
            self._robot_event(i, "watchdog", f"no valid command for {self.latch.timeout:g} s: state 0")
        stopped = self.referee.stopped
        if stopped:
            held = 0
            for cmd in latched:
                if cmd is not STOP and (cmd.state != 0 or cmd.kick > 0):
                    held += 1
            self.counters.held_by_referee += held
            latched = [STOP] * len(latched)
        elif self.state.shootout is not None:  # penalty shoot-out (issue 12): only kicker and keeper move
            moving = self.referee.takes_part
            latched = [c if moving(r.team, r.number) else STOP for c, r in zip(latched, self.robots, strict=True)]
        self.sim.set_commands(latched)
        self.applied = latched
        self.sim.step_decision()
        self.decisions += 1
        before = self.state.mode
        self.snapshot = self._snapshot()  # kept for the match statistics (robosoccer.stats)
        self.state, events = self.referee.step(self.snapshot, self._dt)
        if self.state.mode != before and self.state.mode in (PlayMode.STOPPED, PlayMode.HALF_TIME):
            self._put(*self.referee.placements(self.state))
        self.events.extend(events)
        return events

    def place(self, scene: Scene) -> None:
        """Move the match to ``scene``: ball and robots at rest where it says, every motion
        layer in state 0 with its latch fed now, perception's memory cleared, and — if the
        scene has one — the referee restarted in ``scene.state`` (else the game state stays).
        Every robot of the match must be placed (`ValueError` otherwise)."""
        poses = self._poses(scene)
        if scene.state is not None:
            self.state = self.referee.reset(scene.state)
        self._put(scene.ball, {(p.team, p.number): (p.x, p.y, p.angle) for p in poses})
        t = self.time
        for i in range(len(self.robots)):
            self.latch.reset(i, t)
        self.applied = [STOP] * len(self.robots)

    # -- internals ------------------------------------------------------------------------

    def _fault(self, i: int, fault: Fault, previous: Fault | None) -> None:
        """Robot ``i``'s main controller failed this decision: count it; write a
        ``strategy_fault`` event unless its previous decision ended in the same fault."""
        counters = self.counters
        if fault.kind == STRATEGY_ERROR:
            counters.strategy_errors += 1
        elif fault.kind == INVALID_COMMAND:
            counters.invalid_commands += 1
        elif fault.kind == TIMEOUT:
            counters.timeouts += 1
        robot = self.robots[i]
        key = robot.key()
        counters.per_robot_errors[key] = counters.per_robot_errors.get(key, 0) + 1
        kinds = counters.faults.setdefault(robot.team.value, {})
        kinds[fault.kind] = kinds.get(fault.kind, 0) + 1
        if fault != previous:
            self._robot_event(i, EventKind.STRATEGY_FAULT, fault.describe()[:MAX_DETAIL])

    def _robot_event(self, i: int, kind: str, detail: str) -> None:
        """An event about robot ``i`` now, at its position (world m)."""
        robot = self.robots[i]
        x, y = float(self.sim.pose[i, 0]), float(self.sim.pose[i, 1])
        self.events.append(Event(self.time, kind, robot.team, robot.number, x, y, detail))

    def _poses(self, scene: Scene) -> list[RobotPose]:
        """The scene's pose of every robot, in `robots` order (`ValueError` if one is missing
        or the scene places a robot this match does not have)."""
        placed = {(p.team, p.number): p for p in scene.robots}
        missing = [r.key() for r in self.robots if (r.team, r.number) not in placed]
        if missing or len(placed) != len(self.robots):
            extra = sorted(f"{t.value}_{n}" for t, n in placed if RobotId(t, n) not in self.robots)
            raise ValueError(f"the scene must place exactly this match's robots (missing: {missing}, extra: {extra})")
        return [placed[(r.team, r.number)] for r in self.robots]

    def _referee_views(self, cyan_forward: bool) -> dict[str, RefereeView]:
        """The referee box as each team hears it now, by team name: scores as (own, opponent),
        the restart as "own" / "opponent" / None, its spot in the team's frame. Cyan attacks +x
        if ``cyan_forward`` (magenta then attacks −x)."""
        state = self.state
        mode = _MODE_NAMES[state.mode]
        cyan_score, magenta_score = state.score
        clock, half, stopped = state.clock, state.half, self.referee.stopped
        restart_team = state.restart_team
        cyan_restart = magenta_restart = None
        if restart_team is not None:
            cyan_restart = "own" if restart_team == Team.CYAN else "opponent"
            magenta_restart = "own" if restart_team == Team.MAGENTA else "opponent"
        spot = state.restart_spot
        cyan_spot = magenta_spot = None
        if spot is not None:
            cyan_spot = to_team_frame(spot[0], spot[1], cyan_forward)
            magenta_spot = to_team_frame(spot[0], spot[1], not cyan_forward)
        return {
            _CYAN: _referee_view(
                mode, cyan_score, magenta_score, clock, half, cyan_restart, cyan_spot, stopped
            ),
            _MAGENTA: _referee_view(
                mode, magenta_score, cyan_score, clock, half, magenta_restart, magenta_spot, stopped
            ),
        }

    def _snapshot(self) -> Snapshot:
        """The world now as the referee sees it: ball, every robot, and who touches the ball.

        The engine's arrays are read once each (``tolist`` turns a whole array into Python
        floats at once; per-element ``float(array[i, j])`` reads cost far more).
        """
        sim = self.sim
        reach = self._touch_reach
        bx, by = sim.ball_position[0].tolist()
        bvx, bvy = sim.ball_velocity[0].tolist()
        views = []
        touching = []
        for (team, number, keeper), (x, y, angle), (vx, vy, _), held in zip(
            self._view_ids, sim.pose.tolist(), sim.velocity.tolist(), sim.ir.tolist(), strict=True
        ):
            views.append(_robot_view(team, number, x, y, angle, vx, vy, held, keeper))
            # |dx| or |dy| >= reach makes the distance >= reach (hypot is faithfully rounded)
            if held or (abs(bx - x) < reach and abs(by - y) < reach and math.hypot(bx - x, by - y) < reach):
                touching.append((team, number))
        return _snapshot(self.time, bx, by, bvx, bvy, tuple(views), tuple(touching))

    @cached_property
    def _view_ids(self) -> tuple[tuple[Team, int, bool], ...]:
        """Each robot's (team, number, is goalkeeper) in `robots` order, as `RobotView` takes them."""
        return tuple((r.team, r.number, r.number == 0) for r in self.robots)

    @cached_property
    def _touch_reach(self) -> float:
        """Ball-centre distance within which a robot touches the ball, m (see `TOUCH_MARGIN`)."""
        return self.config.robot.radius + self.config.ball.radius + TOUCH_MARGIN

    def _put(self, ball: tuple[float, float], places: dict[tuple[Team, int], tuple[float, float, float]]) -> None:
        """Ball and robots at rest at ``ball`` and ``places`` (world m, rad); perception forgets."""
        for i, r in enumerate(self.robots):
            self.sim.place_robot(i, *places[(r.team, r.number)])
        self.sim.place_ball(0, *ball)
        self.perception.reset()
