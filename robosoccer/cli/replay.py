"""``robosoccer replay``: look at or verify a match record.

``--verify`` re-simulates the record and compares every entry it stores — ticks' commands,
world states, referee events, the end summary — and checks the file is whole
(`robosoccer.verification`): exit 0 only if all match, 1 on any damage or difference, with one
line naming the byte offset and what was read. ``--png OUT --at T``, ``--gif``, ``--mp4`` and
``--html`` render it; ``--stats`` prints the match statistics (`robosoccer.stats`: the record's
own, or for a record from before them, re-simulated), as JSON with ``--json``; each output is
written under a temporary name beside OUT and renamed onto it, and OUT must be a regular file or
a new name (never a directory, device or FIFO). Without any of them, ``--png`` without ``--at``,
a RECORD that is missing, a directory or not a record, a record from before a model change this
version cannot re-simulate (its header names ``robot.motor.supply_voltage``: before the battery
model), or a refused OUT: one line on stderr and exit 2.
"""

from __future__ import annotations

import argparse
import json
import os
import secrets
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from robosoccer.cli import types
from robosoccer.cli.arguments import Subparsers, add_json, add_quiet
from robosoccer.record import RecordError


def add_parser(sub: Subparsers) -> None:
    """Declare ``replay`` and its flags."""
    replay = sub.add_parser("replay", help="look at or verify a match record", description="Replay a match record.")
    replay.add_argument(
        "record", type=types.existing_file, metavar="RECORD",
        help="a .rsrec (or .rsrec.partial) file of robosoccer play, or an MSL match log .zip (docs/msl.md)",
    )
    replay.add_argument(
        "--verify",
        action="store_true",
        help="check the file is whole and re-simulate it, comparing every command, state, event and the score",
    )
    add_json(replay, "print the --verify outcome (or the --stats) as JSON")
    replay.add_argument(
        "--stats",
        action="store_true",
        help="print the match statistics (the record's, or re-simulated for a record without them)",
    )
    replay.add_argument("--png", type=types.output_file, metavar="OUT", help="write one frame as a PNG (with --at)")
    replay.add_argument("--at", type=types.match_time, metavar="T", help="match time of the --png frame, s (>= 0)")
    replay.add_argument("--gif", type=types.output_file, metavar="OUT", help="write an animated GIF")
    replay.add_argument("--mp4", type=types.output_file, metavar="OUT", help="write an MP4 video")
    replay.add_argument("--html", type=types.output_file, metavar="OUT", help="write a self-contained web viewer page")
    replay.add_argument("--fps", type=types.frame_rate, default=10.0,
                        help="frames per second of match time, > 0 (default 10)")
    add_quiet(replay)
    replay.add_argument(  # MSL match logs (issue 17)
        "--msl-axis", default="auto", metavar="AXES",
        help="MSL log: the axis each team attacks along in its own frame, auto (guess, default), x, y "
        "or A=x|y,B=x|y (docs/msl.md)",
    )
    replay.set_defaults(run=run)


@contextmanager
def replacing(out: str) -> Iterator[str]:
    """A new temporary name beside ``out`` (same suffix, so writers that go by it still can),
    renamed onto ``out`` if the block succeeds — only if ``out`` is then still a regular file or
    absent (`RecordPathError` otherwise) — and removed if not."""
    from robosoccer.record import check_target

    target = Path(out)
    part = target.with_name(f".{target.stem}.{secrets.token_hex(4)}.part{target.suffix}")
    try:
        yield str(part)
        check_target(target, "output")
        os.replace(part, target)
    finally:
        if os.path.lexists(part):
            os.unlink(part)


def _refuse_too_old(path: str) -> None:
    """Raise `RecordTooOldError` (one line, exit 2) if the record at ``path`` predates this
    version's model; anything else wrong with it is left to the path that meets it."""
    from robosoccer.record import read_record
    from robosoccer.resimulation import RecordTooOldError, config_from_header

    try:
        header = read_record(path).header
        if header is not None:
            config_from_header(header)
    except RecordTooOldError as exc:
        raise RecordTooOldError(f"{path}: {exc}") from None
    except (RecordError, OSError, ValueError, KeyError, TypeError):  # reported by the path that meets it
        return


def run(args: argparse.Namespace) -> int:
    """Verify and/or render the record; 0 unless verification failed (1) or the input was unusable (2)."""
    from robosoccer.record import read_record
    from robosoccer.replay import config_from_header, recorded_duration, recorded_events, replay_views, verify

    if args.record.endswith(".zip"):  # an MSL match log (issue 17)
        from robosoccer.cli.msl_log import run_log

        return run_log(args, replacing)
    outputs = [args.png, args.gif, args.mp4, args.html]
    _refuse_too_old(args.record)
    if not args.verify and not args.stats and not any(outputs):
        print(
            "robosoccer replay: give --verify, --stats, --png OUT --at T, --gif OUT, --mp4 OUT or --html OUT",
            file=sys.stderr,
        )
        return 2
    if args.verify and args.stats and args.json:
        print(
            "robosoccer replay: --json prints one object: give --verify or --stats with it, not both", file=sys.stderr
        )
        return 2
    status = 0
    if args.verify:
        outcome = verify(args.record)
        if args.json:
            json.dump(
                {
                    "ok": outcome.ok,
                    "states_checked": outcome.states_checked,
                    "first_mismatch": outcome.first_mismatch,
                    "record_status": outcome.record_status,
                    "entries_checked": outcome.entries_checked,
                    "damage_offset": outcome.damage_offset,
                    "mismatch_offset": outcome.mismatch_offset,
                    "message": outcome.message,
                },
                sys.stdout,
            )
            sys.stdout.write("\n")
        else:
            print(("verified: " if outcome.ok else "NOT VERIFIED: ") + outcome.message)
        status = 0 if outcome.ok else 1
    if args.stats:
        _print_stats(args.record, as_json=args.json)
    if not any(outputs):
        return status
    from tqdm import tqdm

    from robosoccer.render import Renderer, write_gif, write_mp4, write_png
    from robosoccer.webviewer import write_html

    record = read_record(args.record)
    if record.header is None:
        raise RecordError(f"{args.record}: no header ({record.message})")
    if record.status != "complete":
        print(f"robosoccer replay: note: {record.message}", file=sys.stderr)
    config = config_from_header(record.header)
    renderer = Renderer(config.pitch_spec(), config.robot, ball_radius=config.ball.radius)
    duration = recorded_duration(record)
    if args.png:
        if args.at is None:
            print("robosoccer replay: --png needs --at T (seconds of match time)", file=sys.stderr)
            return 2
        fps = config.rates.decision_hz
        target = round(min(max(args.at, 0.0), duration) * fps)
        for k, view in enumerate(replay_views(record, fps)):
            if k == target:
                with replacing(args.png) as part:
                    write_png(view, part, renderer)
                print(f"frame at t = {view.t:.2f} s: {args.png}")
                break
    for out, writer in ((args.gif, write_gif), (args.mp4, write_mp4)):
        if out:
            frames = round(duration * args.fps) + 1
            with replacing(out) as part:  # noqa: SIM117 - the bar closes before the rename, the file after
                with tqdm(total=frames, unit="frame", file=sys.stderr, disable=args.quiet, leave=False) as bar:
                    written = writer(
                        replay_views(record, args.fps), part, renderer, args.fps, progress=lambda n: bar.update(1)
                    )
            print(f"{written} frames at {args.fps:g} fps: {out}")
    if args.html:
        from robosoccer.stats.record import record_stats

        views = list(replay_views(record, args.fps))
        stats = record_stats(record)[0] if record.is_complete else None  # a cut record has no whole match
        title = f"{config.name} seed {record.header['seed']}"
        with replacing(args.html) as part:
            write_html(
                views,
                recorded_events(record),
                part,
                config.pitch_spec(),
                config.robot,
                title,
                ball_radius=config.ball.radius,
                stats=stats,
            )
        print(f"web viewer ({len(views)} frames): {args.html}")
    return status


def _print_stats(path: str, *, as_json: bool) -> None:
    """Print the record's statistics (stored, else re-simulated) as a table or one JSON object."""
    from robosoccer.record import read_record
    from robosoccer.stats import format_stats
    from robosoccer.stats.record import record_stats

    record = read_record(path)
    if record.header is None:
        raise RecordError(f"{path}: no header ({record.message})")
    stats, stored = record_stats(record)
    if as_json:
        json.dump(stats, sys.stdout)
        sys.stdout.write("\n")
        return
    source = "recorded" if stored else "re-simulated (the record has no statistics)"
    print(f"match statistics, {source}:")
    print(format_stats(stats))
