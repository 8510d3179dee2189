"""Access control on the wire: which authenticated peer may write which key.

Built on Zenoh's own user/password authentication and ACL (checked with zenoh 1.10):
each peer authenticates with `transport/auth/usrpwd`, verifies incoming peers against a
credentials file, and enforces, on ingress, rules generated from `configs/access.yaml`.
A put from a user without a write policy for that key is dropped by the receiver.
"""

from __future__ import annotations

from pathlib import Path

from .config import config_path, load_yaml
from .keys import PREFIX

DEFAULT_ACCESS = config_path("access.yaml")
ACCESS_OFF = "off"   # `--access off`: authenticate, but leave who writes what to the router (fleet_section)
READ_MESSAGES = ["declare_subscriber", "query", "reply", "declare_queryable",
                 "liveliness_token", "liveliness_query", "declare_liveliness_subscriber"]
ALL_MESSAGES = ["put", "delete", *READ_MESSAGES]


def load_writers(path: str | Path = DEFAULT_ACCESS) -> dict[str, list[str]]:
    writers = load_yaml(path).get("writers")
    if not isinstance(writers, dict) or not all(isinstance(v, list) for v in writers.values()):
        raise ValueError(f"{path}: 'writers' must map each key to a list of user names")
    return {str(k): [str(u) for u in v] for k, v in writers.items()}


def read_password(path: str | Path) -> str:
    password = Path(path).read_text().strip()
    if not password:
        raise ValueError(f"password file {path} is empty")
    return password


def credential_users(path: str | Path) -> list[str]:
    """User names of a Zenoh credentials file (`user:password` per line)."""
    users = []
    for number, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip():
            continue
        user, sep, password = line.partition(":")
        if not sep or not user or not password:
            raise ValueError(f"{path}:{number}: expected 'user:password'")
        users.append(user)
    return users


def acl_section(writers: dict[str, list[str]], users: list[str]) -> dict:
    """The `access_control` config: default deny, reads for all users, writes per key."""
    rules = [{"id": "read", "permission": "allow", "flows": ["ingress", "egress"],
              "messages": READ_MESSAGES, "key_exprs": [f"{PREFIX}/**"]},
             {"id": "send", "permission": "allow", "flows": ["egress"],
              "messages": ["put", "delete"], "key_exprs": [f"{PREFIX}/**"]}]
    # Reading and sending apply to any remote: a peer we connected to need not have
    # authenticated to us (usrpwd authenticates the connecting side), and a subject with
    # no attributes matches every remote. Writes into this peer are what needs a name.
    subjects = [{"id": "anyone"}]
    policies = [{"rules": ["read", "send"], "subjects": ["anyone"]}]
    for key, allowed in writers.items():
        allowed = [u for u in allowed if u in users]
        if not allowed:
            continue
        rule_id = f"write {key}"
        rules.append({"id": rule_id, "permission": "allow", "flows": ["ingress"], "messages": ["put"],
                      "key_exprs": [f"{PREFIX}/*/{key}"]})
        subjects.append({"id": f"writers of {key}", "usernames": allowed})
        policies.append({"rules": [rule_id], "subjects": [f"writers of {key}"]})
    return {"enabled": True, "default_permission": "deny", "rules": rules, "subjects": subjects,
            "policies": policies}


def fleet_section(robots: list[str]) -> dict:
    """The router's `access_control` for a fleet: each robot id is a user that may send and
    receive only under `langmap/<robot>/`, so no robot's messages reach another robot's peers
    (docs/reliability.md, "A fleet"). Default deny: a robot's put on another's key, its
    subscription there and the router's forwarding of it to the other robot are all refused."""
    rules, subjects, policies = [], [], []
    for robot in robots:
        rules.append({"id": f"own {robot}", "permission": "allow", "flows": ["ingress", "egress"],
                      "messages": ALL_MESSAGES, "key_exprs": [f"{PREFIX}/{robot}/**"]})
        subjects.append({"id": f"robot {robot}", "usernames": [robot]})
        policies.append({"rules": [f"own {robot}"], "subjects": [f"robot {robot}"]})
    return {"enabled": True, "default_permission": "deny", "rules": rules, "subjects": subjects,
            "policies": policies}
