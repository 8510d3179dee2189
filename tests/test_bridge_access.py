"""Access control: only the users configs/access.yaml names may write a key."""

import queue
import time

import pytest

from bridge import keys
from bridge.access import acl_section, credential_users, load_writers
from bridge.messages import Observation, Odometry
from bridge.session import Credentials, Peer

from conftest import wait_until

USERS = {"mapper": "m-secret", "robot": "r-secret", "operator": "o-secret", "visitor": "v-secret"}


@pytest.fixture
def credentials_file(tmp_path):
    path = tmp_path / "credentials.txt"
    path.write_text("".join(f"{u}:{p}\n" for u, p in USERS.items()))
    return str(path)


def test_acl_section_allows_each_key_only_to_its_writers():
    section = acl_section({"observations": ["robot"], "command": ["operator", "ghost"]}, ["robot", "operator"])
    assert section["default_permission"] == "deny"
    writers = {s["id"]: s.get("usernames") for s in section["subjects"]}
    assert writers["anyone"] is None  # reads and sends: any connected peer
    assert writers["writers of observations"] == ["robot"]
    assert writers["writers of command"] == ["operator"]  # users without credentials are dropped
    rule = next(r for r in section["rules"] if r["id"] == "write observations")
    assert rule["key_exprs"] == ["langmap/*/observations"] and rule["messages"] == ["put"]


def test_shipped_access_file_names_a_writer_for_every_input_key():
    writers = load_writers()
    assert writers["observations"] == ["robot"] and writers["annotations"] == ["language"]


def test_bad_credentials_file_is_refused_with_its_line(tmp_path):
    path = tmp_path / "bad.txt"
    path.write_text("robot:pw\nnopassword\n")
    with pytest.raises(ValueError, match="bad.txt:2"):
        credential_users(path)


def test_only_the_robot_user_may_put_observations(endpoint, credentials_file):
    def peer(user, component, **kw):
        return Peer(component, credentials=Credentials(user, USERS[user], credentials_file), **kw)

    mapper = peer("mapper", "mapper", listen=[endpoint], connect=[])
    robot = peer("robot", "robot", listen=[], connect=[endpoint])
    visitor = peer("visitor", "visitor", listen=[], connect=[endpoint])
    impostor = Peer("impostor", credentials=Credentials("robot", "wrong-password", credentials_file),
                    listen=[], connect=[endpoint])
    try:
        assert robot.wait_for_peer() and visitor.wait_for_peer()
        got = queue.Queue()
        mapper.subscribe(keys.observations(), lambda k, payload: got.put(Observation.from_json(payload).seq))

        def delivered():
            robot.put(keys.observations(), Observation(seq=1, stamp=0, odometry=Odometry(0, 0, 0)))
            try:
                return got.get(timeout=0.2) == 1
            except queue.Empty:
                return False

        wait_until(delivered)
        for intruder in (visitor, impostor):
            intruder.put(keys.observations(), Observation(seq=666, stamp=0, odometry=Odometry(0, 0, 0)))
        time.sleep(1.0)
        robot.put(keys.observations(), Observation(seq=2, stamp=0, odometry=Odometry(0, 0, 0)))
        received = [got.get(timeout=5)]
        while not got.empty():
            received.append(got.get())
        assert 666 not in received and 2 in received
        assert not impostor.wait_for_peer(0.5)  # a wrong password never connects
    finally:
        for p in (impostor, visitor, robot, mapper):
            p.close()


@pytest.mark.parametrize("command", [["mapper"], ["language"], ["policy"],
                                     ["robot-sim", "--world", "configs/worlds/hydrant_cone_2H1C_behind.yaml"],
                                     ["oracle", "--world", "configs/worlds/hydrant_cone_2H1C_behind.yaml"]])
def test_every_daemon_takes_the_access_control_flags(command):
    """A daemon that ignored --user would start unauthenticated; each must read the flags."""
    import subprocess
    import sys

    result = subprocess.run([sys.executable, "-m", "bridge.cli", *command, "--user", "robot"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode != 0
    assert "--user needs --password-file and --credentials" in result.stderr
