"""`LinkConfig`: how a match talks to its main controllers (transport, clock, safety times).

Typed, frozen, defaults in code; `robosoccer play` builds one from its flags. No zenoh here.
The watchdog time is the robot's (`MotionSpec.watchdog`), not the link's: the same for every
transport.
"""

from __future__ import annotations

import ipaddress
import math
import re
from dataclasses import dataclass, field

from robosoccer.config import require
from robosoccer.isolation.limits import Limits
from robosoccer.transport.keys import TEAMS, check_match_id

TRANSPORTS = ("local", "zenoh")
DEFAULT_DEADLINE_S = 1.0
"""Lockstep: default wall time the simulator waits for each decision's commands, s."""
DEFAULT_JOIN_TIMEOUT_S = 30.0
"""Default wall time to wait for every main controller to join before tick 0, s."""
ENDPOINT = re.compile(r"(tcp|udp|quic|tls|ws|unixsock-stream)/\S+")
"""A zenoh locator such as ``tcp/127.0.0.1:7447``."""
DEFAULT_RESEND_S = 0.05
"""Lockstep: a sense not answered after this long (wall s) is published again."""


def check_endpoint(endpoint: str) -> str:
    """``endpoint`` if it looks like a zenoh locator (``tcp/127.0.0.1:7447``), else `ValueError`."""
    if not isinstance(endpoint, str) or not ENDPOINT.fullmatch(endpoint):
        raise ValueError(f"endpoint must look like tcp/HOST:PORT, got {endpoint!r}")
    return endpoint


class LinkError(RuntimeError):
    """The link could not be set up (no simulator, a controller that never joined, ...)."""


@dataclass(frozen=True, slots=True)
class LinkConfig:
    """The link between the simulator and the robots' main controllers.

    ``transport`` ``"local"`` calls every strategy in the simulator process (the fast path);
    ``"zenoh"`` sends every sense and command over zenoh. With zenoh, each robot's main
    controller runs in the simulator process (default), in its own process (``spawn``), or
    anywhere (``remote``: started by ``robosoccer strategy``).
    """

    transport: str = "local"
    realtime: bool = False
    """Follow the wall clock instead of lockstep."""
    deadline: float = DEFAULT_DEADLINE_S
    """Lockstep: wall seconds to wait for each decision's commands."""
    spawn: bool = False
    """Run every (non-remote) main controller in its own process."""
    remote: frozenset[tuple[str, int | None]] = field(default_factory=frozenset)
    """Robots whose main controllers are started elsewhere: (team, number), number None = the
    whole team."""
    listen: tuple[str, ...] = ()
    """Endpoints the simulator's zenoh session listens on (default: a free loopback port)."""
    connect: tuple[str, ...] = ()
    """Endpoints (e.g. a router) the simulator's zenoh session connects to."""
    match_id: str | None = None
    """The key namespace (default: the match name)."""
    join_timeout: float = DEFAULT_JOIN_TIMEOUT_S
    resend: float = DEFAULT_RESEND_S
    latency: int = 0
    """Lockstep: decision periods between a sense and the period its command acts in. 0 (the
    default): a command acts in the period of its own sense, the simulator idle while the
    controllers think. 1: the overlapped lockstep — the robot acts on the previous decision, as
    a real robot whose command arrives a frame late, and the exchange with the controllers runs
    while the physics steps (faster over zenoh). Real time ignores it (commands act when they
    arrive)."""
    isolation: Limits = field(default_factory=Limits)
    """Where the strategies that are not registered baselines run, and their budgets
    (`robosoccer.isolation`; the same for every transport)."""

    secure: str | None = None
    """A secure folder (``--secure DIR``, `robosoccer.security.SecureDir`): credentials, access
    control and mutual TLS on the link (docs/protocol.md, "Security"). None: an open link."""

    def __post_init__(self) -> None:
        require(self.transport in TRANSPORTS, f"transport must be one of {TRANSPORTS}, got {self.transport!r}")
        require(self.latency in (0, 1), f"latency must be 0 or 1 decisions, got {self.latency!r}")
        for name in ("deadline", "join_timeout", "resend"):
            value = getattr(self, name)
            require(isinstance(value, int | float) and math.isfinite(value) and value > 0, f"{name} must be > 0")
        if self.transport == "local":
            require(not self.spawn, "--spawn needs --transport zenoh")
            require(not self.remote, "remote controllers need --transport zenoh")
            require(not self.listen and not self.connect, "endpoints need --transport zenoh")
            require(self.secure is None, "--secure needs --transport zenoh")
        else:  # over zenoh each robot's main controller holds its own robot's worker
            require(not self.isolation.per_team, "--worker-per team needs --transport local")
        for endpoint in (*self.listen, *self.connect):
            check_endpoint(endpoint)
        for team, number in self.remote:
            require(team in TEAMS, f"remote team must be one of {TEAMS}, got {team!r}")
            require(number is None or (isinstance(number, int) and number >= 0), "remote robot number must be >= 0")
        if self.match_id is not None:
            try:
                check_match_id(self.match_id)
            except ValueError as exc:
                require(False, str(exc))

    def is_remote(self, team: str, number: int) -> bool:
        return (team, None) in self.remote or (team, number) in self.remote


def endpoint_host(endpoint: str) -> str:
    """The host of a locator: ``tls/127.0.0.2:7447`` → ``127.0.0.2``, ``tcp/[::1]:7447`` → ``::1``."""
    address = check_endpoint(endpoint).split("/", 1)[1].split("#", 1)[0]
    host = address.rpartition(":")[0] or address
    return host[1:-1] if host.startswith("[") and host.endswith("]") else host


def is_loopback(endpoint: str) -> bool:
    """Whether ``endpoint`` listens only on this host (127.0.0.0/8, ::1, localhost, a unix socket)."""
    if endpoint.startswith("unixsock-stream/"):
        return True
    host = endpoint_host(endpoint)
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def open_listen_warning(listen: tuple[str, ...], secure: str | None) -> str | None:
    """The warning for ``--listen`` beyond this host without ``--secure``, or None."""
    exposed = [e for e in listen if not is_loopback(e)]
    if secure is not None or not exposed:
        return None
    return (f"warning: listening on {', '.join(exposed)} without --secure: any host that reaches it can "
            "command and read every robot (add --secure DIR)")


def parse_robots(text: str) -> frozenset[tuple[str, int | None]]:
    """``"cyan"``, ``"magenta/2"``, ``"cyan/0,cyan/1"``, ``"all"`` → a `LinkConfig.remote` set."""
    robots: set[tuple[str, int | None]] = set()
    for item in filter(None, (part.strip() for part in text.split(","))):
        if item == "all":
            robots.update((team, None) for team in TEAMS)
            continue
        team, _, number = item.partition("/")
        require(team in TEAMS, f"robot '{item}': team must be one of {TEAMS}")
        require(number == "" or number.isdigit(), f"robot '{item}': number must be a decimal integer")
        robots.add((team, int(number) if number else None))
    return frozenset(robots)
