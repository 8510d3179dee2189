"""Key expressions of the wire contract (docs/architecture.md, "The wire"): one function per key."""

from .names import ROBOT_ID, is_robot_id

PREFIX = "langmap"
DEFAULT_ROBOT = "robot0"


def check_robot(robot: str) -> str:
    """A robot id (or component name) is one key chunk (bridge/names.py): no '/', '*', '$' or '?'
    may leak into the key space."""
    if not isinstance(robot, str) or not is_robot_id(robot):
        raise ValueError(f"robot id {robot!r} {ROBOT_ID.rule}")
    return robot


def component_of(key: str, robot: str) -> str | None:
    """The component a liveliness key `langmap/<robot>/alive/<component>` names; None for any other
    key (a spoofed token with a wildcard, a bidi character or an extra chunk is nobody)."""
    head = f"{PREFIX}/{robot}/alive/"
    name = key[len(head):] if key.startswith(head) else ""
    return name if is_robot_id(name) else None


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


def policy_costmap(robot: str = DEFAULT_ROBOT) -> str:
    """The cost map a constrained clause is planned on, with its plan (langmap.costmap/1)."""
    return _key(robot, "policy", "costmap")


def policy_decision(robot: str = DEFAULT_ROBOT) -> str:
    """The policy's queryable: its latest `decision` status. Nobody puts on it; it is also the
    name under which the policy reports its own failures on `errors` (a decision it could not
    make), apart from the inputs it refused."""
    return _key(robot, "policy", "decision")


def question(robot: str = DEFAULT_ROBOT) -> str:
    """The policy's clarifying questions (langmap.question/1)."""
    return _key(robot, "question")


def answer(robot: str = DEFAULT_ROBOT) -> str:
    """A person's (or the oracle's) answers to them (langmap.answer/1), read by the policy peer."""
    return _key(robot, "answer")


def status(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "status")


def errors(robot: str = DEFAULT_ROBOT) -> str:
    return _key(robot, "errors")


def alive(robot: str = DEFAULT_ROBOT, component: str = "*") -> str:
    if component != "*":
        check_robot(component)
    return _key(robot, "alive", component)
