"""Shared fixtures: real in-process Zenoh sessions on a private loopback endpoint."""

import time

import pytest

from bridge.session import Peer, free_tcp_endpoint, open_hub


@pytest.fixture
def endpoint():
    """A fresh loopback endpoint, so tests never meet each other's (or a user's) peers."""
    return free_tcp_endpoint()


@pytest.fixture
def hub(endpoint):
    """A tokenless peer listening on `endpoint`: what the other peers of a test connect to."""
    with open_hub(endpoint) as peer:
        yield peer


@pytest.fixture
def make_peer(hub, endpoint):
    """Factory for Peers connected to the hub; all are closed after the test."""
    peers = []

    def make(component: str, robot: str = "robot0") -> Peer:
        peer = Peer(component, robot, listen=["tcp/127.0.0.1:0"], connect=[endpoint])
        assert peer.wait_for_peer(5.0), "peer did not connect to the test hub"
        peers.append(peer)
        return peer

    yield make
    for peer in reversed(peers):
        peer.close()


def wait_until(predicate, timeout: float = 15.0, interval: float = 0.02):
    """Poll `predicate` until truthy (returns its value) or fail after `timeout` seconds (generous:
    a loaded machine delays delivery, and a longer wait costs nothing when the event comes)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f"condition not met within {timeout} s")
