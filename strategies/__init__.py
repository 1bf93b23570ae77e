"""Team strategies: robots' main controllers, a registry, and loading any user strategy.

A strategy spec is one of

- a registered name (``idle``, ``chaser``, ``team``);
- ``module:Class``: a class in an importable module, found as ``python -m module`` would find it,
  so the current working directory comes first on the import path (only while the spec is
  resolved; importing robosoccer changes no ``sys.path``);
- ``path/to/file.py:Class``: a class in a Python file loaded by its path (relative to the current
  working directory), its own directory first on the import path while it loads, as
  ``python path/to/file.py`` would run it; a file is loaded once per process;
- ``policy:path/to/policy.zip``: a policy trained by ``robosoccer train``
  (`robosoccer.learn.policy_strategy`, imported by name as a ``module:Class`` spec is; it needs
  the ``[rl]`` extra, ``pip install -e ".[rl]"``).

The class must follow `strategies.base.Strategy` (``reset(info, rng)`` and ``decide(sense)``) and
take no constructor arguments; the match makes one instance per robot. Anything else is a
`StrategyError` naming the spec and what is missing, before a match starts. A spawned controller
(``play --spawn``) inherits the simulator's working directory and so resolves a spec the same way.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import importlib.util
import inspect
import os
import sys
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from types import ModuleType

from strategies.base import Strategy
from strategies.chaser import Chaser
from strategies.idle import Idle
from strategies.team import TeamPlay

REGISTRY: dict[str, type] = {"idle": Idle, "chaser": Chaser, "team": TeamPlay}
"""Registered strategies by name; contract tests play every one of them."""

PROTOCOL: tuple[tuple[str, tuple[str, ...]], ...] = (("reset", ("info", "rng")), ("decide", ("sense",)))
"""The methods a strategy class must have, with the arguments the match passes them."""


_RESOLVING = threading.RLock()
"""Held while a user spec is resolved: ``sys.path`` is edited for the duration, and controllers
may resolve from several threads (re-entrant: a user module may resolve a spec as it loads)."""


class StrategyError(ValueError):
    """A strategy spec that names nothing loadable."""


POLICY_PREFIX = "policy:"
"""The prefix of a trained-policy spec, ``policy:DIR/policy.zip``."""
POLICY_MODULE = "robosoccer.learn.policy_strategy"
"""Where a trained policy becomes a strategy class (``strategy_class(spec, path)``)."""


def resolve(spec: str) -> type:
    """The class a strategy spec names (registered name, ``module:Class``, ``file.py:Class`` or
    ``policy:FILE``)."""
    if spec in REGISTRY:
        return REGISTRY[spec]
    if spec.startswith(POLICY_PREFIX):
        module = importlib.import_module(POLICY_MODULE)  # by name: the plug-ins import no engine
        policy_class: type = module.strategy_class(spec, spec.removeprefix(POLICY_PREFIX))
        return policy_class
    source, sep, class_name = spec.rpartition(":")
    if not sep or not source or not class_name:
        known = ", ".join(sorted(REGISTRY))
        raise StrategyError(
            f"unknown strategy '{spec}' (registered: {known}; or give module:Class or path/to/file.py:Class)"
        )
    with _RESOLVING:
        module = _load_file(spec, source) if _is_path(source) else _import(spec, source)
    cls = getattr(module, class_name, None)
    if cls is None:
        raise StrategyError(f"strategy '{spec}': {source} has no {class_name}")
    if not isinstance(cls, type):
        raise StrategyError(f"strategy '{spec}': {class_name} is not a class")
    _check_protocol(spec, cls)
    return cls


def make(spec: str) -> Strategy:
    """A fresh instance of the strategy ``spec`` names."""
    instance = resolve(spec)()
    if not isinstance(instance, Strategy):
        raise StrategyError(f"strategy '{spec}' lacks reset(info, rng) and decide(sense)")
    return instance


def _is_path(source: str) -> bool:
    """A spec's part before ``:`` names a file (ends in .py or holds a path separator)."""
    return source.endswith(".py") or "/" in source or os.sep in source


@contextlib.contextmanager
def _first_on_path(directory: str) -> Iterator[None]:
    """``directory`` at the front of ``sys.path`` for the duration (and where it was after)."""
    added = directory not in sys.path
    if added:
        sys.path.insert(0, directory)
    try:
        yield
    finally:
        if added:
            with contextlib.suppress(ValueError):  # the module may have edited sys.path itself
                sys.path.remove(directory)


def _import(spec: str, module_name: str) -> ModuleType:
    """Import ``module_name`` with the working directory first on the path, as ``python -m`` does."""
    try:
        with _first_on_path(os.getcwd()):
            return importlib.import_module(module_name)
    except ImportError as exc:
        raise StrategyError(
            f"strategy '{spec}': cannot import {module_name} (from {os.getcwd()} or the installed packages): {exc}"
        ) from exc
    except (Exception, SystemExit) as exc:  # the user's module body failed: one line, not a traceback
        raise StrategyError(f"strategy '{spec}': importing {module_name} failed: {_describe(exc)}") from exc


def _load_file(spec: str, source: str) -> ModuleType:
    """The module of the Python file ``source`` (loaded once per process, by its resolved path)."""
    path = Path(source).expanduser().resolve()
    if not path.is_file():
        raise StrategyError(f"strategy '{spec}': no file {source} (looked at {path})")
    name = f"_robosoccer_strategy_{path.stem}_{hashlib.sha256(str(path).encode()).hexdigest()[:12]}"
    if name in sys.modules:
        return sys.modules[name]
    loader_spec = importlib.util.spec_from_file_location(name, path)
    if loader_spec is None or loader_spec.loader is None:
        raise StrategyError(f"strategy '{spec}': {source} is not a Python file")
    module = importlib.util.module_from_spec(loader_spec)
    sys.modules[name] = module  # before running it, as import does (dataclasses, pickling look it up)
    try:
        with _first_on_path(str(path.parent)):
            loader_spec.loader.exec_module(module)
    except (Exception, SystemExit) as exc:
        del sys.modules[name]
        raise StrategyError(f"strategy '{spec}': loading {source} failed: {_describe(exc)}") from exc
    return module


def _describe(exc: BaseException) -> str:
    """``Kind: message`` of an exception, on one line, with the file line of a syntax error."""
    if isinstance(exc, SyntaxError):
        return f"SyntaxError: {exc.msg} ({exc.filename}, line {exc.lineno})"
    text = " ".join(str(exc).split())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _check_protocol(spec: str, cls: type) -> None:
    """`StrategyError` unless ``cls()`` works and its reset/decide take the match's arguments."""
    for method, arguments in PROTOCOL:
        wanted = f"{method}({', '.join(arguments)})"
        attribute = getattr(cls, method, None)
        if not callable(attribute):
            raise StrategyError(f"strategy '{spec}': {cls.__name__} has no method {wanted}")
        static = inspect.getattr_static(cls, method)
        bound_to_instance = inspect.isfunction(static)  # a plain method: self comes first
        if not _accepts(attribute, ((object(),) if bound_to_instance else ()) + arguments):
            raise StrategyError(
                f"strategy '{spec}': {cls.__name__}.{method}{_signature(attribute)} cannot be called as {wanted}"
            )
    if not _accepts(cls, ()):
        raise StrategyError(f"strategy '{spec}': {cls.__name__}() must take no arguments (one instance per robot)")


def _signature(function: Callable[..., object]) -> str:
    """``function``'s parameters as written, e.g. ``(self)``."""
    try:
        return str(inspect.signature(function))
    except (TypeError, ValueError):
        return "(...)"


def _accepts(function: Callable[..., object], arguments: tuple[object, ...]) -> bool:
    """Whether ``function`` can be called with ``arguments`` positionally (True if unknowable)."""
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):  # a builtin or C type without a signature
        return True
    try:
        signature.bind(*arguments)
    except TypeError:
        return False
    return True


__all__ = ["POLICY_PREFIX", "REGISTRY", "Strategy", "StrategyError", "make", "resolve"]
