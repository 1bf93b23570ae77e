"""The import rules of DESIGN.md §3 as tests: who may import pymunk, zenoh, PettingZoo/Gymnasium,
what the plug-ins (strategies/, referee/) and the vocabulary may import, that the game loop knows
no adapter, and that the project's modules form no import cycle.

The checker parses (`ast`) every ``.py`` file of robosoccer/, strategies/ and referee/ and reads
every import statement in it: at module level, inside functions and classes, and under
``if TYPE_CHECKING:`` (a dependency the type checker follows is a dependency of the design).
Relative imports are resolved against the importing module's package. Imports made by name at
run time (``importlib.import_module``, as `strategies.load_strategy` does for ``module:Class``
specs) are not statements and are not seen.

Each rule has a test on the real tree and a test that the checker reports a planted violation in
a small synthetic tree (``tmp_path``), so no rule can hold only because the checker sees nothing.
"""

from __future__ import annotations

import ast
import itertools
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
"""The project root: the tree the rules are checked on."""

PACKAGES = ("robosoccer", "strategies", "referee")
"""The top-level packages whose every file is read."""

VOCABULARY = (
    "robosoccer.game",  # game state, play modes, events, match rules, snapshots, teams (module or package)
    "robosoccer.command",  # Command: what a strategy returns
    "robosoccer.sense",  # Sense, MatchInfo: what a strategy is given
    "robosoccer.view",  # View: the world message (renderers, watchers)
    "robosoccer.pitch",  # PitchSpec: the field's geometry
    "robosoccer.units",  # unit conversions
    "robosoccer.config",  # the specs' validation and TOML overrides (require, ConfigError, override)
    "robosoccer.ball",  # BallSpec
    "robosoccer.rates",  # RatesSpec
    "robosoccer.perception_spec",  # PerceptionSpec and its presets
)
"""The shared vocabulary of DESIGN.md §3 (specs, commands/messages, state, events, protocols,
geometry): the modules (or packages) that strategies/ and referee/ may import and that import
nothing of the engine. Each entry is a dotted prefix: ``robosoccer.game`` covers the module and,
once it is a package, its submodules.

Not in it, though they hold specs: `robosoccer.robot.spec` (RobotSpec lives in the engine's
``robot/`` room, whose package runs on import) and `robosoccer.match_config` (it imports
`robosoccer.robot.spec`). A plug-in that needs their figures gets them through the vocabulary
(`MatchRules`, `Bodies`, `Sense`)."""

PLUGIN_THIRD_PARTY = ("numpy",)
"""Beyond the standard library and the vocabulary, what plug-ins and the vocabulary may import."""

PLUGINS = ("strategies", "referee")
"""The plug-in packages: each sees only the vocabulary, and never the other."""

CONFINED = {
    "pymunk": "robosoccer.physics",
    "zenoh": "robosoccer.transport",
    "pettingzoo": "robosoccer.env",
    "gymnasium": "robosoccer.env",
    "cryptography": "robosoccer.security",  # the secure link's certificates
    "ray": "robosoccer.tournament.engine_ray",  # issue 15: an optional extra, only the Ray engine needs it
    "openskill": "robosoccer.tournament.rating",  # issue 15: one module rates, the rest sees `Rating`
    "torch": "robosoccer.learn",  # the [rl] extra: training, evaluation and trained policies only
    "stable_baselines3": "robosoccer.learn",
    "tensorboard": "robosoccer.learn",
}
"""A third-party library and the only room that may import it. Gymnasium is used today only by
`robosoccer.env` (spaces, EzPickle), as PettingZoo is; DESIGN names it nowhere else."""

GAME_LOOP = ("robosoccer.match", "robosoccer.simulation", "robosoccer.robot", "robosoccer.physics", "referee")
"""The game: the match loop, the simulation, the motion layer, the physics and the referee."""

ADAPTERS = ("robosoccer.env", "robosoccer.transport", "robosoccer.cli", "zenoh", "pettingzoo", "gymnasium")
ADAPTERS += ("robosoccer.tournament", "ray", "openskill")  # issue 15: tournaments drive matches, never the reverse
ADAPTERS += ("robosoccer.learn", "torch", "stable_baselines3")  # training and policies drive matches, never the reverse
"""What wraps the game (the PettingZoo env, the zenoh link, the command line) and their libraries:
the game loop imports none of them (DESIGN.md §3: "the match loop knows nothing of PettingZoo or
zenoh; env and transport wrap it")."""


@dataclass(frozen=True, slots=True)
class Import:
    """One imported name: ``import a.b`` gives ``a.b``; ``from a.b import c`` gives ``a.b.c``
    (a submodule or an attribute: prefix rules treat both as under ``a.b``)."""

    module: str
    """The importing module, dotted (a package is named by its ``__init__``'s package)."""
    path: str
    """Its file, relative to the tree root, with ``/`` separators."""
    line: int
    name: str
    """The absolute dotted name imported (relative imports resolved)."""

    def __str__(self) -> str:
        return f"{self.path}:{self.line}: {self.module} imports {self.name}"


def within(name: str, prefixes: str | Iterable[str]) -> bool:
    """Whether the dotted ``name`` is one of ``prefixes`` or under one of them (``a.b`` is under ``a``)."""
    if isinstance(prefixes, str):
        prefixes = (prefixes,)
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def is_stdlib(name: str) -> bool:
    return name.split(".", maxsplit=1)[0] in sys.stdlib_module_names


def imports_in(source: str, module: str, path: str, is_package: bool) -> list[Import]:
    """Every import statement of one file, wherever it stands in the file."""
    package = module if is_package else module.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(source, filename=path)):
        if isinstance(node, ast.Import):
            found += [Import(module, path, node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                if node.level - 1 >= len(parts):
                    raise ValueError(f"{path}:{node.lineno}: relative import beyond the top-level package")
                base = ".".join(parts[: len(parts) - (node.level - 1)])
                base = f"{base}.{node.module}" if node.module else base
            else:
                base = node.module or ""
            for alias in node.names:
                name = base if alias.name == "*" else f"{base}.{alias.name}"
                found.append(Import(module, path, node.lineno, name))
    return found


@dataclass(frozen=True, slots=True)
class Tree:
    """The modules of one source tree and everything they import."""

    modules: frozenset[str]
    imports: tuple[Import, ...]

    def by(self, prefixes: str | Iterable[str]) -> list[Import]:
        """The imports made by modules under ``prefixes``."""
        prefixes = tuple((prefixes,) if isinstance(prefixes, str) else prefixes)
        return [i for i in self.imports if within(i.module, prefixes)]

    def resolve(self, name: str) -> str | None:
        """The project module an imported name loads: the longest prefix of it that is a module
        (``robosoccer.game.Event`` → ``robosoccer.game``); None outside the project."""
        parts = name.split(".")
        for n in range(len(parts), 0, -1):
            candidate = ".".join(parts[:n])
            if candidate in self.modules:
                return candidate
        return None

    def edges(self) -> dict[str, dict[str, Import]]:
        """The module graph: importer → {imported project module: the first import that makes the edge}.

        Only the module named is an edge, not its parent packages (``import a.b.c`` runs ``a`` and
        ``a.b`` first, but a package's ``__init__`` re-exporting its submodules is no cycle)."""
        graph: dict[str, dict[str, Import]] = {m: {} for m in self.modules}
        for imp in self.imports:
            target = self.resolve(imp.name)
            if target is not None and target != imp.module:
                graph[imp.module].setdefault(target, imp)
        return graph


def scan(root: Path) -> Tree:
    """Read every ``.py`` file of the project packages under ``root``."""
    modules = set()
    imports: list[Import] = []
    for top in PACKAGES:
        for file in sorted((root / top).rglob("*.py")):
            rel = file.relative_to(root)
            parts = list(rel.with_suffix("").parts)
            is_package = parts[-1] == "__init__"
            if is_package:
                parts.pop()
            module = ".".join(parts)
            modules.add(module)
            imports += imports_in(file.read_text(encoding="utf-8"), module, rel.as_posix(), is_package)
    return Tree(frozenset(modules), tuple(imports))


# --- the rules: each returns its violations, readable one per line -------------------------------


def confinement_violations(tree: Tree) -> list[str]:
    """Imports of a confined library (`CONFINED`) from outside its room."""
    return [
        f"{imp}  ({library} belongs to {room})"
        for library, room in CONFINED.items()
        for imp in tree.imports
        if within(imp.name, library) and not within(imp.module, room)
    ]


def plugin_violations(tree: Tree) -> list[str]:
    """Imports by a plug-in of anything but its own package, the vocabulary, the stdlib and numpy."""
    return [
        str(imp)
        for plugin in PLUGINS
        for imp in tree.by(plugin)
        if not (within(imp.name, (plugin, *VOCABULARY, *PLUGIN_THIRD_PARTY)) or is_stdlib(imp.name))
    ]


def plugin_crossing_violations(tree: Tree) -> list[str]:
    """Imports of one plug-in package by another."""
    return [str(imp) for plugin in PLUGINS for imp in tree.by(plugin) if within(imp.name, set(PLUGINS) - {plugin})]


def game_loop_violations(tree: Tree) -> list[str]:
    """Imports of an adapter by the game loop."""
    return [str(imp) for imp in tree.by(GAME_LOOP) if within(imp.name, ADAPTERS)]


def vocabulary_violations(tree: Tree) -> list[str]:
    """Imports by the vocabulary of anything but the vocabulary, the stdlib and numpy."""
    return [
        str(imp)
        for imp in tree.by(VOCABULARY)
        if not (within(imp.name, (*VOCABULARY, *PLUGIN_THIRD_PARTY)) or is_stdlib(imp.name))
    ]


def cycle_through(tree: Tree, start: str) -> str | None:
    """The shortest import cycle through ``start``, as ``a -> b -> a`` with each edge's file and
    line, or None if ``start`` is on no cycle (breadth-first from ``start`` back to it)."""
    graph = tree.edges()
    came_from: dict[str, str] = {}
    frontier = [start]
    while frontier:
        following = []
        for module in frontier:
            for target in sorted(graph[module]):
                if target == start:
                    return chain_text(graph, start, module, came_from)
                if target not in came_from:
                    came_from[target] = module
                    following.append(target)
        frontier = following
    return None


def chain_text(graph: dict[str, dict[str, Import]], start: str, last: str, came_from: dict[str, str]) -> str:
    """``start -> ... -> last -> start`` with the ``path:line`` of each edge."""
    chain = [last]
    while chain[-1] != start:
        chain.append(came_from[chain[-1]])
    chain = [*reversed(chain), start]
    where = ", ".join(f"{graph[a][b].path}:{graph[a][b].line}" for a, b in itertools.pairwise(chain))
    return " -> ".join(chain) + f"  ({where})"


def cycles(tree: Tree) -> list[str]:
    """One readable cycle per module that is on one."""
    return [chain for module in sorted(tree.modules) if (chain := cycle_through(tree, module))]


# --- the real tree -----------------------------------------------------------------------------


@cache
def project() -> Tree:
    return scan(ROOT)


def test_the_checker_sees_the_whole_tree() -> None:
    """Guards every rule below against passing on an empty or misread tree."""
    tree = project()
    for name in (*PACKAGES, "robosoccer.physics.world", "robosoccer.transport.session", "robosoccer.env.soccer_env"):
        assert name in tree.modules, name
    for prefixes in (VOCABULARY, GAME_LOOP, PLUGINS, CONFINED.values()):
        for prefix in prefixes:
            assert any(within(m, prefix) for m in tree.modules), f"{prefix} names no module"
    for library in CONFINED:
        assert any(within(i.name, library) for i in tree.imports), f"nobody imports {library}: rule is vacuous"
    assert len(tree.imports) > 500
    assert any(i.name == "robosoccer.transport.zenoh_link.ZenohLink" for i in tree.imports), "function-level import"
    assert tree.edges()["robosoccer.cli.root"], "the cli root imports its subcommands"


def test_pymunk_zenoh_pettingzoo_gymnasium_stay_in_their_rooms() -> None:
    assert confinement_violations(project()) == []


def test_plugins_import_only_the_vocabulary() -> None:
    assert plugin_violations(project()) == []


def test_strategies_and_referee_never_import_each_other() -> None:
    assert plugin_crossing_violations(project()) == []


def test_the_game_loop_knows_no_adapter() -> None:
    assert game_loop_violations(project()) == []


def test_the_vocabulary_imports_nothing_of_the_engine() -> None:
    assert vocabulary_violations(project()) == []


@pytest.mark.parametrize("module", sorted(project().modules))
def test_module_is_on_no_import_cycle(module: str) -> None:
    chain = cycle_through(project(), module)
    assert chain is None, f"import cycle: {chain}"


# --- the checker catches planted violations ----------------------------------------------------


def plant(root: Path, files: dict[str, str]) -> Tree:
    """A synthetic tree under ``root``: the three packages (empty ``__init__``s) plus ``files``
    (path → source; missing package ``__init__``s are created), scanned."""
    for top in PACKAGES:
        (root / top).mkdir(parents=True, exist_ok=True)
        (root / top / "__init__.py").touch()
    for rel, source in files.items():
        file = root / rel
        for parent in file.relative_to(root).parents[:-1]:
            (root / parent).mkdir(parents=True, exist_ok=True)
            (root / parent / "__init__.py").touch()
        file.write_text(source)
    return scan(root)


def only(violations: Sequence[str], *expected: str) -> None:
    """The violations reported are exactly those at the ``path:line``s expected."""
    assert sorted(v.split(": ")[0] for v in violations) == sorted(expected), violations


def test_checker_catches_pymunk_zenoh_gymnasium_outside_their_rooms(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/physics/world.py": "import pymunk\nimport pymunk.batch\n",
            "robosoccer/transport/session.py": "import zenoh\n",
            "robosoccer/env/env.py": "from gymnasium import spaces\nfrom pettingzoo import ParallelEnv\n",
            "robosoccer/simulation.py": "def step():\n    import pymunk.batch\n",
            "robosoccer/match.py": "from zenoh import Session\n",
            "robosoccer/render/draw.py": "import gymnasium.spaces as s\n",
            "strategies/net.py": "class A:\n    def f(self):\n        from pettingzoo.utils import wrappers\n",
        },
    )
    only(
        confinement_violations(tree),
        "robosoccer/simulation.py:2",
        "robosoccer/match.py:1",
        "robosoccer/render/draw.py:1",
        "strategies/net.py:3",
    )


def test_checker_catches_a_plugin_importing_the_engine(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/game/__init__.py": "",
            "robosoccer/game/state.py": "",
            "robosoccer/sensing.py": "",
            "robosoccer/robot/spec.py": "",
            "strategies/good.py": (
                "import math\nimport numpy as np\nfrom robosoccer.game.state import GameState\n"
                "from robosoccer.command import Command\nfrom strategies import base\nfrom . import base\n"
            ),
            "strategies/bad.py": "from robosoccer.robot.spec import RobotSpec\n",
            "referee/bad.py": "import msgspec\n\ndef f():\n    from robosoccer import sensing\n",
            "referee/worse.py": "from robosoccer import match_config\nimport robosoccer\n",
        },
    )
    only(
        plugin_violations(tree),
        "strategies/bad.py:1",
        "referee/bad.py:1",
        "referee/bad.py:4",
        "referee/worse.py:1",
        "referee/worse.py:2",
    )


def test_checker_catches_strategies_and_referee_importing_each_other(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "strategies/peek.py": "import referee.goal\n",
            "referee/rule.py": "from strategies import Strategy\n",
            "referee/goal.py": "from .rule import Rule\nfrom referee import rule\n",
        },
    )
    only(plugin_crossing_violations(tree), "strategies/peek.py:1", "referee/rule.py:1")
    assert len(plugin_violations(tree)) == 2


def test_checker_catches_the_game_loop_importing_an_adapter(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/match.py": "from robosoccer.game import GameState\nfrom robosoccer.transport import link\n",
            "robosoccer/match_config.py": "from robosoccer.env import SoccerEnv\n",
            "robosoccer/simulation.py": "def f():\n    import pettingzoo\n",
            "robosoccer/robot/motion.py": "from ..cli import main\n",
            "robosoccer/physics/world.py": "from robosoccer import env\n",
            "referee/referee.py": "from robosoccer.transport.config import LinkConfig\n",
            "robosoccer/transport/link.py": "from robosoccer.match import Match\n",
            "robosoccer/play.py": "from robosoccer.transport.link import open_link\n",
        },
    )
    only(
        game_loop_violations(tree),
        "robosoccer/match.py:2",
        "robosoccer/simulation.py:2",
        "robosoccer/robot/motion.py:1",
        "robosoccer/physics/world.py:1",
        "referee/referee.py:1",
    )


def test_checker_catches_the_vocabulary_importing_the_engine(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/config.py": "import tomllib\n",
            "robosoccer/game/__init__.py": "from robosoccer.game.state import GameState\n",
            "robosoccer/game/state.py": "from robosoccer.config import require\nfrom ..robot import spec\n",
            "robosoccer/pitch.py": "import math\nimport numpy\n",
            "robosoccer/sense.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from robosoccer.match import M\n",
            "robosoccer/command.py": "import msgspec\n",
        },
    )
    only(
        vocabulary_violations(tree),
        "robosoccer/game/state.py:2",
        "robosoccer/sense.py:3",
        "robosoccer/command.py:1",
    )


def test_checker_finds_a_cycle_and_shows_it_as_a_chain(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/transport/__init__.py": "from robosoccer.transport.link import open_link\n",
            "robosoccer/transport/link.py": "def open_link():\n    from .zenoh_link import ZenohLink\n",
            "robosoccer/transport/zenoh_link.py": "from robosoccer.transport import codec\nfrom . import pacer\n",
            "robosoccer/transport/codec.py": "",
            "robosoccer/transport/pacer.py": "from robosoccer.transport.link import Pacer\n",
            "robosoccer/cli/__init__.py": "from robosoccer.cli.root import main\n",
            "robosoccer/cli/root.py": "from robosoccer.cli import play\n",
            "robosoccer/cli/play.py": "from robosoccer.transport import link\n",
        },
    )
    assert cycle_through(tree, "robosoccer.transport.link") == (
        "robosoccer.transport.link -> robosoccer.transport.zenoh_link -> robosoccer.transport.pacer -> "
        "robosoccer.transport.link  (robosoccer/transport/link.py:2, robosoccer/transport/zenoh_link.py:2, "
        "robosoccer/transport/pacer.py:1)"
    )
    on_cycle = {chain.split(" -> ")[0] for chain in cycles(tree)}
    assert on_cycle == {"robosoccer.transport.link", "robosoccer.transport.zenoh_link", "robosoccer.transport.pacer"}
    for module in ("robosoccer.transport", "robosoccer.transport.codec", "robosoccer.cli", "robosoccer.cli.root"):
        assert cycle_through(tree, module) is None, module


def test_relative_imports_resolve_against_the_importing_package(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/robot/__init__.py": "from .spec import RobotSpec\nfrom . import pid\n",
            "robosoccer/robot/pid.py": "from ..units import RPM\nfrom .. import config\nfrom . import *\n",
        },
    )
    names = {(i.module, i.name) for i in tree.imports}
    assert names == {
        ("robosoccer.robot", "robosoccer.robot.spec.RobotSpec"),
        ("robosoccer.robot", "robosoccer.robot.pid"),
        ("robosoccer.robot.pid", "robosoccer.units.RPM"),
        ("robosoccer.robot.pid", "robosoccer.config"),
        ("robosoccer.robot.pid", "robosoccer.robot"),
    }
    assert tree.resolve("robosoccer.robot.spec.RobotSpec") == "robosoccer.robot"
    assert tree.resolve("numpy.linalg") is None
    pid_import = Import("robosoccer.robot", "robosoccer/robot/__init__.py", 2, "robosoccer.robot.pid")
    assert tree.edges()["robosoccer.robot"] == {"robosoccer.robot.pid": pid_import}, "no self-edge"


# --- link faults (issue 14): the fault stage sits above every transport ------------------------

LINK_FAULTS = "robosoccer.link_faults"
"""The fault stage: the same faults for every transport, so it reaches no transport but the codec."""
TRANSPORT_AGNOSTIC = ("robosoccer.transport.codec",)
"""The one transport module the stage may use: the wire format, for message sizes (no zenoh)."""


def link_faults_violations(tree: Tree) -> list[str]:
    """Imports by the fault stage of a transport module other than the codec."""
    return [
        str(imp)
        for imp in tree.by(LINK_FAULTS)
        if within(imp.name, "robosoccer.transport") and not within(imp.name, TRANSPORT_AGNOSTIC)
    ]


def test_the_link_faults_know_no_transport_but_the_codec() -> None:
    tree = project()
    assert any(within(m, LINK_FAULTS) for m in tree.modules), "the rule is vacuous"
    assert link_faults_violations(tree) == []


def test_checker_catches_the_link_faults_importing_a_transport(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/link_faults/stage.py": "from robosoccer.transport.codec import encode\n"
            "from robosoccer.transport.zenoh_link import ZenohLink\n",
            "robosoccer/link_faults/link.py": "def f():\n    from robosoccer.transport import link\n",
        },
    )
    only(link_faults_violations(tree), "robosoccer/link_faults/stage.py:2", "robosoccer/link_faults/link.py:2")


# MSL room (issue 17): the RefBox server and the MSL logs speak TCP and files, never zenoh,
# PettingZoo or the command line (DESIGN.md §3.1: "robosoccer/msl/ … no zenoh there").
MSL_ROOM = "robosoccer.msl"


def msl_violations(tree: Tree) -> list[str]:
    """Imports of an adapter by the MSL room."""
    return [str(imp) for imp in tree.by((MSL_ROOM,)) if within(imp.name, ADAPTERS)]


def test_the_msl_room_imports_no_adapter() -> None:
    assert msl_violations(project()) == []


def test_checker_catches_the_msl_room_importing_an_adapter(tmp_path: Path) -> None:
    tree = plant(
        tmp_path,
        {
            "robosoccer/msl/server.py": "import socket\nimport zenoh\n",
            "robosoccer/msl/export.py": "def f():\n    from robosoccer.cli import main\n",
            "robosoccer/msl/feed.py": "from robosoccer.game import GameState\n",
        },
    )
    only(msl_violations(tree), "robosoccer/msl/server.py:2", "robosoccer/msl/export.py:2")
