"""`TournamentSpec`: what a tournament file says, typed and frozen, with defaults in code.

A tournament file (TOML) states the match, the format, the seeds per pairing and the entrants::

    match = "3v3"                 # a match file (beside the tournament file or the working
                                  # directory) or a bundled name
    format = "round_robin"        # round_robin | gauntlet | swiss
    seeds = 4                     # per pairing; every seed is played twice, sides swapped
    duration = 120                # optional: simulated seconds per game, as `play --duration`
    entrants = ["team", "chaser", "idle", "mymodule:MyTeam"]
    seed = 0                      # optional: the tournament seed every game seed derives from
    challenger = "mymodule:MyTeam"  # gauntlet only (default: the first entrant)
    rounds = 3                    # swiss only (default: ceil(log2(entrants)))

Unknown keys, values of the wrong type or out of range, a missing ``entrants``, an entrant spec
that names no loadable strategy and a match that does not load are a `ConfigError` naming the key
and the file (`robosoccer.config` patterns), raised before anything is written.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import strategies
from robosoccer.config import ConfigError, FieldValueError, bounded, check_ranges, load_toml, override
from robosoccer.isolation.limits import DEFAULT_MEMORY_MIB, DEFAULT_START_S, is_baseline
from robosoccer.isolation.probe import probe
from robosoccer.match_config import MatchConfig, load_match
from robosoccer.record import MAX_SEED

FORMATS = ("round_robin", "gauntlet", "swiss")
"""Tournament formats: everyone against everyone, one challenger against the field, or Swiss
rounds (entrants of equal points meet, no pairing twice while another is possible)."""
MAX_ENTRANTS = 64
MAX_SEEDS = 1000
MAX_ROUNDS = 100


@dataclass(frozen=True, slots=True)
class TournamentSpec:
    """A tournament. ``duration`` in simulated seconds (None: every game to full time)."""

    match: str = "3v3"
    """The match file every game plays (a path, or the name of a bundled one)."""
    format: str = "round_robin"
    """One of `FORMATS`."""
    seeds: int = bounded(4, 1, MAX_SEEDS)
    """Seeds per pairing; each seed is played twice, sides (colour, kick-off, half) swapped."""
    duration: float | None = None
    """Stop every game after this many simulated seconds (``robosoccer play --duration``)."""
    entrants: tuple[str, ...] = ()
    """Strategy specs (registered name, ``module:Class`` or ``file.py:Class``), each once."""
    seed: int = bounded(0, 0, MAX_SEED)
    """The tournament seed: every game's seed derives from it and the pairing (`game_seed`)."""
    challenger: str | None = None
    """Gauntlet: the entrant who plays everyone else (default: the first)."""
    rounds: int | None = None
    """Swiss: the number of rounds (default: ceil(log2(entrants)), at least 1)."""
    name: str = "tournament"
    """Shown in reports; the tournament file's stem by default."""

    def __post_init__(self) -> None:
        check_ranges(self)
        if self.format not in FORMATS:
            raise FieldValueError("format", f"must be one of {', '.join(FORMATS)}, got {self.format!r}")
        if self.duration is not None and not (math.isfinite(self.duration) and 0 < self.duration <= 86_400):
            raise FieldValueError("duration", f"must be a number of seconds in (0, 86400], got {self.duration!r}")
        if len(self.entrants) > MAX_ENTRANTS:
            raise FieldValueError("entrants", f"at most {MAX_ENTRANTS} entrants, got {len(self.entrants)}")
        for spec in self.entrants:
            if not spec or spec.strip() != spec:
                raise FieldValueError("entrants", f"an entrant must be a strategy spec without spaces, got {spec!r}")
        twice = sorted({spec for spec in self.entrants if self.entrants.count(spec) > 1})
        if twice:
            raise FieldValueError("entrants", f"each entrant once; listed twice: {', '.join(twice)}")
        if self.challenger is not None:
            if self.format != "gauntlet":
                raise FieldValueError("challenger", 'only a gauntlet has a challenger (format = "gauntlet")')
            if self.entrants and self.challenger not in self.entrants:
                raise FieldValueError("challenger", f"must be one of the entrants, got {self.challenger!r}")
        if self.rounds is not None:
            if self.format != "swiss":
                raise FieldValueError("rounds", 'only a Swiss tournament has rounds (format = "swiss")')
            if not 1 <= self.rounds <= MAX_ROUNDS:
                raise FieldValueError("rounds", f"must be in [1, {MAX_ROUNDS}], got {self.rounds!r}")

    @property
    def the_challenger(self) -> str:
        """Gauntlet: the challenger (the first entrant unless the file names one)."""
        return self.challenger if self.challenger is not None else self.entrants[0]

    @property
    def swiss_rounds(self) -> int:
        """Swiss: the rounds played (``rounds``, or ceil(log2(entrants)), at least 1)."""
        if self.rounds is not None:
            return self.rounds
        return max(1, math.ceil(math.log2(max(2, len(self.entrants)))))

    def to_dict(self) -> dict[str, Any]:
        """Plain data (the journal's header)."""
        data = asdict(self)
        data["entrants"] = list(self.entrants)
        return data


def load_tournament(path: str | Path) -> tuple[TournamentSpec, MatchConfig]:
    """Read a tournament file and load its match; every error is a one-line `ConfigError`.

    The ``match`` value is resolved once: a ``.toml`` path that exists beside the tournament
    file wins (stored as an absolute path, so the journal and the printed ``robosoccer play``
    commands mean the same file from any working directory); otherwise a path from the working
    directory (made absolute) or a bundled name, as ``robosoccer play`` finds it.
    """
    path = Path(path)
    table = load_toml(path)
    if "entrants" not in table:
        raise ConfigError(f"key 'entrants' missing in {path}: give a list of 2 or more strategy specs")
    table.setdefault("name", path.stem)
    spec = override(TournamentSpec(), table, source=path)
    if len(spec.entrants) < 2:
        raise ConfigError(f"key 'entrants' in {path}: a tournament needs 2 or more entrants, got {len(spec.entrants)}")
    for number, entrant in enumerate(spec.entrants):
        try:
            if is_baseline(entrant):
                strategies.resolve(entrant)
            else:  # a stranger's module body runs in a probe process, not in the tournament's
                probe(entrant, DEFAULT_MEMORY_MIB, DEFAULT_START_S)
        except strategies.StrategyError as exc:
            raise ConfigError(f"key 'entrants[{number}]' in {path}: {exc}") from None
    beside = path.parent / spec.match
    if spec.match.endswith(".toml") and beside.is_file():
        match = str(beside.resolve())
    elif spec.match.endswith(".toml") and Path(spec.match).is_file():
        match = str(Path(spec.match).resolve())
    else:
        match = spec.match
    try:
        config = load_match(match)
    except ConfigError as exc:
        raise ConfigError(f"key 'match' in {path}: {exc}") from None
    return replace(spec, match=match), config


def plan_sha256(spec: TournamentSpec, config: MatchConfig) -> str:
    """A digest of everything the games depend on: the spec and the match's resolved config.

    The journal stores it, so ``--resume`` refuses a DIR whose games were played from another
    tournament file or another version of the match file."""
    text = json.dumps({"spec": spec.to_dict(), "config": config.to_dict()}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
