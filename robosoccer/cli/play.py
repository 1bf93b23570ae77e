"""``robosoccer play``: run a headless match; progress on stderr, the final score on stdout.

The link flags say how the robots' main controllers are reached (docs/protocol.md): over zenoh by
default, in process with ``--transport local``, in their own processes with ``--spawn``, or on other
hosts with ``--remote``. Bad link values are a `ConfigError` (exit 2); a finished match exits 0.

Every argument is checked before any file is touched (one line on stderr, exit 2; the previous
record stays as it was). The record is written as ``<path>.partial`` and renamed at full time
(`robosoccer.record.destination`); Ctrl-C and SIGTERM end the match with one line saying where
that partial record is, exit 130 and 143; a failed record write (a full disk) says what was kept,
exit 1.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from robosoccer.cli import types
from robosoccer.cli.arguments import (
    Subparsers,
    add_endpoints,
    add_isolation,
    add_json,
    add_quiet,
    add_secure,
    add_wait,
    config_errors,
    isolation_limits,
    secure_folder,
)
from robosoccer.cli.interruption import keeping_the_record
from robosoccer.transport.config import DEFAULT_DEADLINE_S, TRANSPORTS, LinkConfig, parse_robots

if TYPE_CHECKING:
    from tqdm import tqdm

    from robosoccer.match import Match
    from robosoccer.match_config import MatchConfig
    from robosoccer.msl.server import RefboxConfig
    from robosoccer.render.window import LiveWindow


def add_parser(sub: Subparsers) -> None:
    """Declare ``play``, its output flags and its link group."""
    play = sub.add_parser(
        "play",
        help="run a headless match",
        description="Run a headless match; progress on stderr, the final score on stdout.",
    )
    play.add_argument("match", metavar="MATCH", help="a match file, or the name of one in matches/ (e.g. 3v3)")
    play.add_argument("--seed", type=types.seed, default=0, help="seed of the match, 0 to 2**64-1 (default 0)")
    play.add_argument(
        "--duration", type=types.positive_seconds, metavar="S", help="stop after S simulated seconds (> 0)"
    )
    play.add_argument("--cyan", metavar="SPEC", help="cyan strategy: a registered name, module:Class or file.py:Class")
    play.add_argument("--magenta", metavar="SPEC", help="magenta strategy (as --cyan)")
    play.add_argument(
        "--record",
        type=types.record_file,
        metavar="PATH",
        help="where to write the record, replacing a file there at full time (default: the first free "
        "records/<match>-seed<N>.rsrec, ...-2.rsrec, ...); written as PATH.partial until then",
    )
    add_json(play, "print one JSON summary object on stdout")
    add_quiet(play)
    play.add_argument("--view", action="store_true", help="show the match in a window while it runs (needs a display)")
    link = play.add_argument_group("link", "how the robots' main controllers are reached (docs/protocol.md)")
    link.add_argument(
        "--transport",
        choices=TRANSPORTS,
        default="zenoh",
        help="zenoh: every sense and command over zenoh (default); local: strategies called in process",
    )
    link.add_argument("--spawn", action="store_true", help="run every robot's main controller in its own process")
    link.add_argument("--realtime", action="store_true", help="follow the wall clock instead of lockstep")
    link.add_argument(
        "--deadline",
        type=types.positive_seconds,
        default=DEFAULT_DEADLINE_S,
        metavar="S",
        help=f"lockstep: wall seconds to wait for each decision's commands (default {DEFAULT_DEADLINE_S:g})",
    )
    link.add_argument(
        "--latency",
        type=int,
        choices=(0, 1),
        default=0,
        metavar="N",
        help="lockstep: decisions until a command acts; 0 (default) waits for the controllers every "
        "decision; 1 overlaps their thinking with the physics (a frame late, as on a real robot; faster)",
    )
    link.add_argument(
        "--watchdog",
        type=types.positive_seconds,
        default=None,
        metavar="S",
        help="simulated seconds without a valid command before a robot stops in state 0 "
        "(sets robot.motion.watchdog; default: the match file's, 0.1)",
    )
    add_endpoints(link, "--listen", "where the simulator listens (default tcp/127.0.0.1:<free port>); repeatable")
    add_endpoints(link, "--connect", "connect the simulator to a router, e.g. tcp/10.0.0.5:7447; repeatable")
    link.add_argument(
        "--remote",
        action="append",
        default=[],
        metavar="ROBOTS",
        help="robots whose controllers run elsewhere (robosoccer strategy): cyan, magenta/2, all, "
        "comma-separated; repeatable",
    )
    link.add_argument("--match-id", metavar="ID", help="the zenoh key namespace (default: the match name)")
    link.add_argument(  # link faults (issue 14)
        "--link-faults",
        metavar="PROFILE",
        help="seeded faults on the link (loss, bursts, delay, reordering, duplication, a bandwidth cap): "
        "a TOML file or a bundled profile (wifi, msl); replaces the match file's [link] (docs/protocol.md, Faults)",
    )
    add_wait(link, "every controller (and with --refbox both base stations) to join")
    add_secure(link)  # secure link (issue 14)
    # MSL RefBox 2.0 base-station server (issue 17, docs/msl.md)
    play.add_argument(
        "--refbox",
        metavar="[HOST:]PORT",
        help="serve the MSL RefBox 2.0 protocol to two team base stations on TCP (host default "
        "127.0.0.1; MSL's port is 28097); their worldstates go into the record",
    )
    add_isolation(play.add_argument_group("isolation", "where strategies that are not registered baselines run "
                                          "(docs/isolation.md)"), teams=True)
    play.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Play the match (to full time or ``--duration``) and print its score, or its JSON summary."""
    from robosoccer.config import override
    from robosoccer.match_config import load_match
    from robosoccer.play import run_match

    config = load_match(args.match)
    if args.link_faults is not None:  # link faults (issue 14): the profile replaces [link]
        from robosoccer.link_faults.spec import load_link_faults

        config = dataclasses.replace(config, link=load_link_faults(args.link_faults))
    if args.watchdog is not None:  # the robot firmware's watchdog, `MotionSpec.watchdog`
        config = override(config, {"robot": {"motion": {"watchdog": args.watchdog}}}, source="the --watchdog flag")
    bar = MatchProgress(full_time=2 * config.rules.half_duration, duration=args.duration, disabled=args.quiet)
    window = _open_window(config, args.view)
    view_every = max(1, config.rates.decision_hz // VIEW_FPS)

    def progress(match: Match) -> None:
        if window is not None and match.decisions % view_every == 0:
            window.show(match.view())
        if args.quiet or match.decisions % config.rates.decision_hz:
            return
        bar.show(match)

    record = Path(args.record) if args.record else None
    link = _link_config(args)
    refbox = _refbox_config(args, config)
    try:
        outcome = keeping_the_record(
            lambda on_record: run_match(
                config,
                args.seed,
                duration=args.duration,
                cyan=args.cyan,
                magenta=args.magenta,
                record=record,
                progress=progress if window is not None or not args.quiet else None,
                link=link,
                on_record=on_record,
                refbox=refbox,
            ),
            before_report=bar.close,
        )
    finally:
        bar.close()
        if window is not None:
            window.close()
    if isinstance(outcome, int):
        return outcome
    result = outcome
    if args.json:
        json.dump(result.to_json(), sys.stdout)
        sys.stdout.write("\n")
    else:
        shootout = result.outcome.get("shootout")  # a knock-out tie's penalty shoot-out (issue 12)
        decided = ""
        if shootout is not None:
            winner = result.outcome["winner"]
            verdict = "drawn" if winner is None else f"{winner} wins"
            decided = f", penalties {shootout['cyan']} – {shootout['magenta']}, {verdict}"
        print(
            f"{result.match} seed {result.seed}: cyan {result.score['cyan']} – {result.score['magenta']} magenta"
            f"{decided} ({result.sim_seconds:.0f} s simulated in {result.wall_seconds:.1f} s, "
            f"{result.realtime_factor:.0f}x real time)"
        )
        print(f"record: {result.record}")
        for team, row in result.counters["strategies"].items():  # isolation: where each team's output went
            if row["log"] is not None:
                print(f"{team} strategy log: {row['log']}")
    return 0


VIEW_FPS = 10
"""Frames per simulated second shown by ``play --view``."""


def _open_window(config: MatchConfig, wanted: bool) -> LiveWindow | None:
    """A live window for ``--view``, or None (with a note on stderr) where no display exists."""
    if not wanted:
        return None
    from robosoccer.render import Renderer
    from robosoccer.render.window import LiveWindow, display_available

    if not display_available():
        print("robosoccer play: --view needs a display; playing headless", file=sys.stderr)
        return None
    renderer = Renderer(config.pitch_spec(), config.robot, ball_radius=config.ball.radius, scale=40.0)
    return LiveWindow(renderer, title=f"robosoccer {config.name}")


def _refbox_config(args: argparse.Namespace, config: MatchConfig) -> RefboxConfig | None:
    """The `RefboxConfig` of ``--refbox [HOST:]PORT`` (bounded by ``--wait``) with the match
    file's ``[refbox]`` hosts and team addresses, or None."""
    if args.refbox is None:
        return None
    from robosoccer.msl.server import RefboxConfig, parse_endpoint

    with config_errors():
        host, port = parse_endpoint(args.refbox)
        return RefboxConfig(
            host=host, port=port, wait=args.wait, addresses=config.refbox.addresses, hosts=config.refbox.hosts
        )


def _link_config(args: argparse.Namespace) -> LinkConfig:
    """The `LinkConfig` of ``robosoccer play``'s link flags (bad values: `ConfigError`)."""
    with config_errors():
        remote = frozenset().union(*(parse_robots(text) for text in args.remote))
        link = LinkConfig(
            transport=args.transport,
            realtime=args.realtime,
            deadline=args.deadline,
            spawn=args.spawn,
            remote=remote,
            listen=tuple(args.listen),
            connect=tuple(args.connect),
            match_id=args.match_id,
            join_timeout=args.wait,
            latency=args.latency,
            secure=args.secure,
            isolation=isolation_limits(args),
        )
    secure_folder(link.secure, link.listen)  # secure link (issue 14): warn on an open listen, make DIR
    return link


@dataclass(frozen=True, slots=True)
class Progress:
    """Where a match is, on ``play``'s two clocks, and how fast it runs."""

    played: float
    """Played time, s: the referee's match clock over both halves (it stops during stoppages),
    capped at full time."""
    simulated: float
    """Simulated time, s: the physics clock since the start (it never stops)."""
    score: tuple[int, int]
    """Goals of cyan, magenta."""
    wall: float
    """Wall time since ``play`` started, s (start-up included)."""
    speed: float | None
    """Simulated seconds per wall second since the bar first showed; None at first."""
    left: float | None
    """Wall seconds left, a linear estimate from the bar's advance; None before it moved."""


def progress_text(now: Progress, full_time: float, duration: float | None) -> str:
    """The text after the bar: the clock the bar counts toward its end (played seconds toward
    full time, or simulated seconds toward ``--duration``) first, then the other clock, the score,
    the speed, the wall time and the wall time left. Every number is rounded for a person (no
    float noise) and every field is filled (speed and estimate are left out until there is one)."""
    from tqdm import tqdm

    played = f"played {now.played:.1f}"
    simulated = f"simulated {now.simulated:.0f}"
    if duration is None:
        clocks = f"{played}/{full_time:g} s (referee clock), {simulated} s"
    else:
        clocks = f"{simulated}/{duration:g} s, {played} s (referee clock)"
    cyan, magenta = now.score
    text = f"{clocks}, cyan {cyan}:{magenta} magenta"
    if now.speed is not None:
        text += f", {now.speed:.0f}x real time"
    text += f", {tqdm.format_interval(now.wall)} wall"
    if now.left is not None:
        text += f", ~{tqdm.format_interval(now.left)} left"
    return text


class MatchProgress:
    """``play``'s progress bar on stderr, shown from the first simulated second on (so a bad
    argument's one-line error comes alone), and gone at the end. The bar counts played seconds
    toward full time, or simulated seconds toward ``--duration``."""

    def __init__(self, *, full_time: float, duration: float | None, disabled: bool) -> None:
        self.full_time = full_time
        self.duration = duration
        self.total = full_time if duration is None else duration
        self.disabled = disabled
        self.started = time.perf_counter()
        self.first: tuple[float, float, float] | None = None
        """(wall, simulated, bar count) when the bar first showed."""
        self.bar: tqdm[None] | None = None

    def show(self, match: Match) -> None:
        """Draw ``match``'s progress."""
        if self.disabled:
            return
        state = match.state
        played = min((state.half - 1) * self.full_time / 2 + state.clock, self.full_time)
        count = min(played if self.duration is None else match.time, self.total)
        wall = time.perf_counter() - self.started
        if self.first is None:
            self.first = (wall, match.time, count)
        wall0, simulated0, count0 = self.first
        speed = (match.time - simulated0) / (wall - wall0) if wall > wall0 else None
        left = (self.total - count) * (wall - wall0) / (count - count0) if count > count0 else None
        now = Progress(played, match.time, state.score, wall, speed, left)
        text = progress_text(now, self.full_time, self.duration)
        bar_format = "{percentage:3.0f}%|{bar}| " + text.replace("{", "{{").replace("}", "}}")
        if self.bar is None:
            from tqdm import tqdm

            self.bar = tqdm(total=self.total, initial=count, file=sys.stderr, leave=False, bar_format=bar_format)
            return
        self.bar.bar_format = bar_format
        self.bar.n = count
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
