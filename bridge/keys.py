"""Key expressions of the wire contract (docs/architecture.md, the wire): one function per key."""

import re

PREFIX = "langmap"
DEFAULT_ROBOT = "robot0"
_ROBOT_ID = re.compile(r"^[A-Za-z0-9_\-]{1,64}$")


def check_robot(robot: str) -> str:
    """A robot id is one key chunk: no '/', '*', '$' or '?' may leak into the key space."""
    if not isinstance(robot, str) or not _ROBOT_ID.match(robot):
        raise ValueError(f"robot id {robot!r} must be 1-64 letters, digits, '_' or '-'")
    return robot


def _key(robot: str, *rest: str) -> str:
    return "/".join((PREFIX, check_robot(robot)) + rest)


def command(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "command")


def language_parse(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "language", "parse")


def annotations(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "annotations")


def observations(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "observations")


def map_distribution(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "map", "distribution")


def map_compact(robot: str = DEFAULT_ROBOT) -> str:
    """The same stream in the compact encoding (langmap.map.compact/1, docs/contracts.md): each
    distinct node once, so the policy decodes an update in milliseconds."""
    return _key(robot, "map", "compact")


def map_query(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "map")


def policy_action(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "policy", "action")


def status(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "status")


def errors(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "errors")


def alive(robot: str = DEFAULT_ROBOT, component: str = "*") -> str:
    if component != "*":
        check_robot(component)
    return _key(robot, "alive", component)
