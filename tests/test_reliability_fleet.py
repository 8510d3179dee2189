"""A fleet through one router (docs/reliability.md): with an ACL per robot id, no robot's
messages reach another robot's peers, and a robot's own peers still hear each other."""

import json
import queue
import time

import pytest

from bridge import keys
from bridge.access import ACCESS_OFF
from bridge.config import config_path
from bridge.router import open_router
from bridge.session import Credentials, Peer, free_tcp_endpoint
from tests.conftest import wait_until

CLIENT = config_path("client.json5")


def client(robot, endpoint, credentials, component="peer"):
    peer = Peer(component, robot, config=CLIENT, connect=[endpoint], token=False,
                credentials=Credentials(robot, f"pw-{robot}", str(credentials), ACCESS_OFF))
    assert peer.wait_for_peer(10.0)
    return peer


def heard(peer, key) -> queue.Queue:
    inbox: queue.Queue = queue.Queue()
    peer.subscribe(key, lambda k, p: inbox.put((k, p)))
    return inbox


def test_no_robots_messages_reach_another_robots_peers(tmp_path):
    credentials = tmp_path / "fleet.txt"
    credentials.write_text("robot1:pw-robot1\nrobot2:pw-robot2\n")
    endpoint = free_tcp_endpoint()
    with open_router([endpoint], credentials) as _, \
            client("robot1", endpoint, credentials, "mapper") as mapper1, \
            client("robot1", endpoint, credentials, "robot-sim") as sim1, \
            client("robot2", endpoint, credentials, "mapper") as mapper2, \
            client("robot2", endpoint, credentials, "policy") as policy2:
        own = heard(mapper1, keys.observations("robot1"))
        spies = [heard(policy2, "langmap/**"), heard(policy2, keys.observations("robot1"))]  # robot2 eavesdropping
        own2 = heard(policy2, keys.observations("robot2"))
        forged = heard(mapper1, keys.command("robot1"))
        time.sleep(1.0)                                          # subscriptions reach the router
        wait_until(lambda: sim1.put(keys.observations("robot1"), b'{"n": 1}') or not own.empty(), timeout=10)
        mapper2.put(keys.command("robot1"), b"go to the door")  # robot2 writing robot1's command
        mapper2.put(keys.observations("robot2"), b'{"n": 2}')   # robot2's own key: fine, robot1 must not hear it
        time.sleep(1.0)
        assert own.get_nowait()[0] == keys.observations("robot1")
        assert forged.empty()
        heard_by_robot2 = [k for spy in spies for k, _ in list(spy.queue)]
        assert heard_by_robot2 and all(k == keys.observations("robot2") for k in heard_by_robot2)
        assert own2.get_nowait()[0] == keys.observations("robot2")   # robot2's peers still hear each other


def impatient_client(tmp_path):
    """configs/client.json5, but giving up after 3 s instead of retrying forever (a client's
    session opens only once it has reached the router)."""
    path = tmp_path / "impatient.json5"
    path.write_text(json.dumps({"mode": "client", "scouting": {"multicast": {"enabled": False}},
                                "connect": {"endpoints": [], "timeout_ms": 3000, "exit_on_failure": True}}))
    return path


def test_a_robot_without_valid_credentials_never_connects(tmp_path):
    credentials = tmp_path / "fleet.txt"
    credentials.write_text("robot1:pw-robot1\n")
    endpoint, config = free_tcp_endpoint(), impatient_client(tmp_path)
    with open_router([endpoint], credentials):
        with pytest.raises(Exception):
            Peer("mapper", "robot1", config=config, connect=[endpoint], token=False,
                 credentials=Credentials("robot1", "guess", str(credentials), ACCESS_OFF))
        with Peer("mapper", "robot1", config=config, connect=[endpoint], token=False,
                  credentials=Credentials("robot1", "pw-robot1", str(credentials), ACCESS_OFF)) as member:
            assert member.wait_for_peer(5.0)
