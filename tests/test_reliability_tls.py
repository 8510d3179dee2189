"""TLS (docs/reliability.md): with certificates generated here by the `openssl` CLI, a peer whose
certificate the langmap CA signed connects and is heard; one signed by another CA, one with no
certificate, and one speaking plain TCP never connect."""

import queue
import subprocess

import pytest

from bridge import keys
from bridge.session import Peer, Tls, free_tcp_endpoint
from tests.conftest import wait_until


def openssl(*argv, cwd):
    subprocess.run(["openssl", *argv], cwd=cwd, check=True, capture_output=True, timeout=60)


def authority(directory, name):
    """A CA and one certificate it signed for localhost: (cert, key, ca) paths."""
    directory.mkdir()
    openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2", "-subj", f"/CN={name} CA",
            "-keyout", "ca.key", "-out", "ca.pem", cwd=directory)
    openssl("req", "-newkey", "rsa:2048", "-nodes", "-subj", "/CN=localhost", "-keyout", "peer.key",
            "-out", "peer.csr", cwd=directory)
    (directory / "san.ext").write_text("subjectAltName=DNS:localhost,IP:127.0.0.1\n")
    openssl("x509", "-req", "-in", "peer.csr", "-CA", "ca.pem", "-CAkey", "ca.key", "-CAcreateserial",
            "-days", "2", "-extfile", "san.ext", "-out", "peer.pem", cwd=directory)
    return Tls(str(directory / "peer.pem"), str(directory / "peer.key"), str(directory / "ca.pem"))


@pytest.fixture
def certificates(tmp_path):
    return authority(tmp_path / "langmap", "langmap"), authority(tmp_path / "rogue", "rogue")


def tls_endpoint():
    return free_tcp_endpoint().replace("tcp/127.0.0.1", "tls/localhost")


def test_a_peer_with_a_valid_certificate_connects_and_one_without_never_does(certificates):
    good, rogue = certificates
    endpoint = tls_endpoint()
    with Peer("mapper", listen=[endpoint], connect=[], tls=good, token=False) as hub:
        heard: queue.Queue = queue.Queue()
        hub.subscribe(keys.observations(), lambda k, p: heard.put(p))
        foreign = Tls(rogue.cert, rogue.key, good.ca)      # trusts us, but its certificate is not ours
        for stranger in (dict(tls=foreign), dict(tls=rogue), dict()):
            plain = endpoint.replace("tls/", "tcp/") if not stranger else endpoint
            with Peer("robot-sim", listen=[], connect=[plain], token=False, **stranger) as intruder:
                assert not intruder.wait_for_peer(3.0)
                intruder.put(keys.observations(), b"forged")
        with Peer("robot-sim", listen=[], connect=[endpoint], tls=good, token=False) as member:
            assert member.wait_for_peer(10.0)
            wait_until(lambda: member.put(keys.observations(), b"real") or not heard.empty(), timeout=10)
        assert set(heard.queue) == {b"real"}


def test_tls_flags_go_together(tmp_path):
    from bridge.session import tls_from_args
    from types import SimpleNamespace
    with pytest.raises(ValueError, match="go together"):
        tls_from_args(SimpleNamespace(tls_cert="a.pem", tls_key=None, tls_ca=None))
    with pytest.raises(FileNotFoundError, match="--tls-ca"):
        Tls(__file__, __file__, str(tmp_path / "missing.pem")).section()
