"""The simulator's command channel and the controller's sense ring, on real sessions: a wait
that gets no command ends at its timeout (the alarm's wake-up), a command ends it at once, and
`RemoteController.stop` wakes a serving thread blocked in ``recv``."""

from __future__ import annotations

import threading
import time

import zenoh

from robosoccer.command import Command
from robosoccer.transport import keys
from robosoccer.transport.codec import command_message, encode
from robosoccer.transport.controller import RemoteController
from robosoccer.transport.inbox import CommandInbox
from robosoccer.transport.session import open_session
from robosoccer.transport.simulator import SimulatorNode

MATCH = "wakeups"
ROBOTS = [("cyan", 0), ("magenta", 0)]


def test_a_wait_ends_at_its_timeout_or_when_the_commands_are_in(endpoint: str) -> None:
    with open_session("peer", (endpoint,)) as simulator, open_session("peer", (), (endpoint,)) as robot:
        inbox = CommandInbox(MATCH, ROBOTS)
        node = SimulatorNode(simulator, MATCH, ROBOTS, inbox, [b"{}", b"{}"])
        try:
            inbox.set_alive(0, True)
            inbox.set_alive(1, True)
            inbox.begin(0)
            started = time.monotonic()
            assert node.wait({0, 1}, 0.05) == {0, 1}
            waited = time.monotonic() - started
            assert 0.05 <= waited < 1.0

            publisher = robot.declare_publisher(keys.command_key(MATCH, "cyan", 0))
            payload = encode(command_message(MATCH, "cyan", 0, 0, 0, Command(1, 0.0, 100.0, False)))
            deadline = time.monotonic() + 10.0
            while time.monotonic() < deadline and node.wait({0}, 0.05):
                publisher.put(payload)  # until the route is up; the first accepted one ends the wait
            assert inbox.missing({0, 1}) == {1}
            assert inbox.take()[0] is not None
        finally:
            node.close()


def test_stop_wakes_a_controller_blocked_in_recv(endpoint: str) -> None:
    with open_session("peer", (endpoint,)) as session:
        controller = RemoteController(session, MATCH, "cyan", 0, "idle")
        controller._subscriber = session.declare_subscriber(  # what `start` declares, without a simulator
            keys.sense_key(MATCH, "cyan", 0), zenoh.handlers.RingChannel(1)
        )
        thread = threading.Thread(target=controller.serve, daemon=True)
        thread.start()  # blocked in recv, or about to be: either way stop ends it
        controller.stop()
        thread.join(5.0)
        assert not thread.is_alive()
        controller.close()
