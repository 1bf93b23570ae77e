"""Whether the ``[rl]`` extra (torch, Stable-Baselines3) is installed: one check, one message."""

from __future__ import annotations

import importlib

RL_INSTALL = 'pip install -e ".[rl]"'
"""How to install the extra, as the error says it."""
RL_MODULES = ("torch", "stable_baselines3")


def missing_rl() -> str | None:
    """The first module of the extra that cannot be imported, or None if all can."""
    for name in RL_MODULES:
        try:
            importlib.import_module(name)
        except ImportError:
            return name
    return None


def rl_message(what: str) -> str | None:
    """The one-line error for ``what`` (e.g. "robosoccer train") without the extra, or None."""
    name = missing_rl()
    if name is None:
        return None
    return f"{what} needs the [rl] extra ({name} is not installed): {RL_INSTALL}"
