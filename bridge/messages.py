"""Message schemas of the wire contract (DESIGN.md, Wire contract).

Each top-level message is a dataclass with a schema tag; `Cls.from_json(payload)`
validates (types, required fields, finite numbers, sizes, cross-references) and raises
`WireError` naming the field; `obj.to_json()` encodes. Unknown fields are ignored so
that peers may add fields without breaking older readers.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Literal, Optional

from .schema import MAX_LIST, Message, WireError, decode, dumps, dumps_fields, encode, parse_json

MAX_DIRECTION_CHARS = 2000

Point = tuple[float, float]
Segment = tuple[float, float, float, float]
Cov2 = tuple[tuple[float, float], tuple[float, float]]


def _need(ok: bool, field_name: str, reason: str) -> None:
    if not ok:
        raise WireError(field_name, reason)


def _label(value: str, field_name: str = "label") -> None:
    _need(bool(value.strip()), field_name, "must be a non-empty label")


def _positive(values, field_name: str, count: int) -> None:
    _need(len(values) == count, field_name, f"must have {count} entries, got {len(values)}")
    for i, v in enumerate(values):
        _need(v > 0, f"{field_name}[{i}]", f"must be positive, got {v}")


def _covariance(cov, field_name: str) -> None:
    n = len(cov)
    for i, row in enumerate(cov):
        _need(len(row) == n, f"{field_name}[{i}]", f"must have {n} entries")
    for i in range(n):
        _need(cov[i][i] >= 0, f"{field_name}[{i}][{i}]", "a variance must not be negative")
        for j in range(i):
            _need(math.isclose(cov[i][j], cov[j][i], rel_tol=1e-6, abs_tol=1e-9),
                  f"{field_name}[{i}][{j}]", "covariance must be symmetric")


# ---------------------------------------------------------------- command

@dataclass
class Command(Message):
    """A direction from a user: a Zenoh put of plain UTF-8 text or of this JSON."""

    SCHEMA = "langmap.command/1"
    text: str
    id: Optional[str] = None

    def validate(self) -> None:
        _need(bool(self.text.strip()), "text", "must not be empty")
        _need(len(self.text) <= MAX_DIRECTION_CHARS, "text",
              f"is {len(self.text)} characters, more than the {MAX_DIRECTION_CHARS} allowed")

    @classmethod
    def from_payload(cls, payload: bytes | str) -> "Command":
        """Accept JSON `{"text", "id"}` (schema tag optional) or bare text."""
        raw = payload.decode("utf-8", errors="strict") if isinstance(payload, (bytes, bytearray)) else payload
        if raw.lstrip().startswith("{"):
            data = parse_json(raw)
            if isinstance(data, dict) and "schema" not in data:
                data = {"schema": cls.SCHEMA, **data}
            return cls.from_dict(data)
        return cls.from_dict({"schema": cls.SCHEMA, "text": raw})


# ---------------------------------------------------------------- observation

@dataclass
class Odometry:
    """Relative motion since the previous observation, robot frame."""

    dx: float
    dy: float
    dtheta: float
    sigma: list[float] = field(default_factory=lambda: [0.05, 0.05, 0.02])

    def validate(self) -> None:
        _positive(self.sigma, "sigma", 3)


@dataclass
class Detection:
    """An object seen this step, position in the robot frame."""

    label: str
    x: float
    y: float
    sigma: list[float] = field(default_factory=lambda: [0.2, 0.2])

    def validate(self) -> None:
        _label(self.label)
        _positive(self.sigma, "sigma", 2)


@dataclass
class RegionObservation:
    """The region the robot is in; `transition` is true on the step it entered it."""

    label: str
    transition: bool = False
    extent: Optional[list[Point]] = None  # polygon, robot frame

    def validate(self) -> None:
        _label(self.label)
        _need(self.extent is None or len(self.extent) >= 3, "extent", "a polygon needs at least 3 vertices")


@dataclass
class Sensor:
    range: float
    fov: float  # radians, full angle

    def validate(self) -> None:
        _need(self.range > 0, "range", "must be positive")
        _need(0 < self.fov <= 2 * math.pi + 1e-9, "fov", "must be in (0, 2π] radians")


@dataclass
class PlaceNode:
    id: str
    x: float
    y: float
    frontier: bool = False

    def validate(self) -> None:
        _label(self.id, "id")


@dataclass
class Places:
    """A place-graph update: the place reached and the known places/edges around it."""

    visited: Optional[str] = None
    nodes: list[PlaceNode] = field(default_factory=list)
    edges: list[tuple[str, str]] = field(default_factory=list)

    def validate(self) -> None:
        ids = [n.id for n in self.nodes]
        known = set(ids)
        _need(len(known) == len(ids), "nodes", "place ids must be unique")
        _need(self.visited is None or self.visited in known, "visited",
              f"place {self.visited!r} is not among the nodes")
        for i, (a, b) in enumerate(self.edges):
            for end in (a, b):
                _need(end in known, f"edges[{i}]", f"unknown place {end!r}")


@dataclass
class Observation(Message):
    """What the robot sensed after a move (DESIGN.md observation)."""

    SCHEMA = "langmap.observation/1"
    seq: int
    stamp: float
    odometry: Odometry
    detections: list[Detection] = field(default_factory=list)
    region: Optional[RegionObservation] = None
    sensor: Optional[Sensor] = None
    occluders: Optional[list[Segment]] = None  # wall segments seen, robot frame
    places: Optional[Places] = None
    regions: Optional[list[RegionObservation]] = None  # known-map mode: every region, extent in the robot frame

    def validate(self) -> None:
        _need(self.seq >= 0, "seq", "must not be negative")


# ---------------------------------------------------------------- language

@dataclass
class Entity:
    ref: str
    label: str
    kind: Literal["object", "region"] = "object"

    def validate(self) -> None:
        _label(self.ref, "ref")
        _label(self.label)


@dataclass
class Relation:
    relation: str
    figure: str
    ground: Optional[str] = None  # a goal-only relation ("to the hydrant") has no ground

    def validate(self) -> None:
        _label(self.relation, "relation")


@dataclass
class Annotations(Message):
    """Entities and relations a direction implies (thesis §5.2)."""

    SCHEMA = "langmap.annotations/1"
    command_id: str
    entities: list[Entity] = field(default_factory=list)
    relations: list[Relation] = field(default_factory=list)

    def validate(self) -> None:
        refs = [e.ref for e in self.entities]
        _need(len(set(refs)) == len(refs), "entities", "entity refs must be unique")
        for i, r in enumerate(self.relations):
            _need(r.figure in refs, f"relations[{i}].figure", f"unknown entity ref {r.figure!r}")
            _need(r.ground is None or r.ground in refs, f"relations[{i}].ground",
                  f"unknown entity ref {r.ground!r}")


@dataclass
class SDC:
    """An extended spatial description clause (thesis §3.1, §5.1)."""

    verb: Optional[str] = None
    relation: Optional[str] = None
    landmark: Optional[str] = None
    nav_relation: Optional[str] = None
    nav_landmark: Optional[str] = None


@dataclass
class Constraint:
    """One constraint of a behavior: where the path goes or ends, relative to what."""

    kind: Literal["path", "goal", "heading"]
    relation: Optional[str] = None
    landmark: Optional[str] = None


@dataclass
class Behavior:
    sdc_index: int
    action: str
    constraints: list[Constraint] = field(default_factory=list)


@dataclass
class Parse(Message):
    """The language peer's reading of a command."""

    SCHEMA = "langmap.parse/1"
    command_id: str
    text: str
    sdcs: list[SDC]
    annotations: Annotations
    behaviors: list[Behavior] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


# ---------------------------------------------------------------- map distribution

@dataclass
class MapNode:
    id: str
    kind: Literal["object", "region"]
    label: str
    status: Literal["observed", "hypothesized"]
    mean: Point
    cov: Cov2
    extent: Optional[list[Point]] = None  # region polygon, map frame

    def validate(self) -> None:
        _covariance(self.cov, "cov")

    @staticmethod
    def wire_key(value: Any) -> Optional[tuple]:
        """The interning key of a node's JSON object (bridge.schema): its fields when each has
        exactly the JSON type it needs, so that equal keys decode to equal nodes; else None
        (decoded on its own, naming any fault). Unknown fields do not count: they are ignored."""
        if type(value) is not dict:
            return None
        g = value.get
        mean, cov, extent = g("mean"), g("cov"), g("extent")
        if not (type(mean) is list and len(mean) == 2 and type(cov) is list and len(cov) == 2
                and type(cov[0]) is list and len(cov[0]) == 2 and type(cov[1]) is list and len(cov[1]) == 2):
            return None
        key = (g("id"), g("kind"), g("label"), g("status"), *mean, *cov[0], *cov[1])
        if set(map(type, key)) - _KEY_TYPES:
            return None
        if extent is None:
            return key + (None,)
        if type(extent) is not list or any(type(p) is not list or len(p) != 2 for p in extent):
            return None
        points = tuple(map(tuple, extent))
        if set(map(type, itertools.chain.from_iterable(points))) - _NUMBER_TYPES:
            return None
        return key + (points,)


_NUMBER_TYPES = {int, float}          # never bool: True == 1 would merge a bad node into a good one
_KEY_TYPES = _NUMBER_TYPES | {str}


@dataclass
class Particle:
    weight: float
    nodes: list[MapNode] = field(default_factory=list)
    edges: list[tuple[str, str, str]] = field(default_factory=list)  # (figure, ground, relation)

    def validate(self) -> None:
        _need(self.weight >= 0, "weight", "must not be negative")


@dataclass
class RobotEstimate:
    x: float
    y: float
    theta: float
    cov: list[list[float]] = field(default_factory=lambda: [[0.0] * 3 for _ in range(3)])

    def validate(self) -> None:
        _need(len(self.cov) == 3, "cov", "must be 3x3")
        _covariance(self.cov, "cov")


@dataclass
class MapDistribution(Message):
    """The mapper's distribution of semantic maps after an update (thesis Eq. 5.9)."""

    SCHEMA = "langmap.map/1"
    seq: int
    observation_seq: int
    stamp: float
    ess: float
    robot: RobotEstimate
    places: Places = field(default_factory=Places)
    particles: list[Particle] = field(default_factory=list)
    command_id: Optional[str] = None

    def validate(self) -> None:
        _need(self.ess >= 0, "ess", "must not be negative")
        total = sum(p.weight for p in self.particles)
        _need(not self.particles or abs(total - 1.0) < 1e-6, "particles",
              f"weights must sum to 1, got {total}")

    # The JSON is assembled from one text per node, so a node shared by many particles (the
    # mapper shares a Track's views; a decoded distribution shares interned nodes) is encoded
    # once, and the mapper can hand in the texts it keeps with its views (`node_json`).

    def to_json(self, node_json: Optional[Callable[[MapNode], str]] = None) -> str:
        """`langmap.map/1`: every particle lists its nodes in full (the stream's shape)."""
        node_json = node_json or _encoded_once()
        particles = [dumps_fields((), p, {"nodes": "[" + ",".join(map(node_json, p.nodes)) + "]"})
                     for p in self.particles]
        return dumps_fields([("schema", dumps(self.SCHEMA))], self, {"particles": "[" + ",".join(particles) + "]"})

    def to_compact_json(self, node_json: Optional[Callable[[MapNode], str]] = None) -> str:
        """`langmap.map.compact/1`: each distinct node once in `nodes`; a particle's `nodes` are
        indices into it. Decodes (`from_json`) to a distribution equal to the v1 one."""
        node_json = node_json or _encoded_once()
        index: dict[str, int] = {}
        particles = [dumps_fields((), p, {"nodes": dumps([index.setdefault(t, len(index))
                                                          for t in map(node_json, p.nodes)])})
                     for p in self.particles]
        return dumps_fields([("schema", dumps(COMPACT_MAP_SCHEMA)), ("nodes", "[" + ",".join(index) + "]")], self,
                            {"particles": "[" + ",".join(particles) + "]"})

    @classmethod
    def from_dict(cls, data: Any) -> "MapDistribution":
        """Either encoding; a compact one is checked (`nodes[j]...`, `particles[i].nodes[k]`) then
        read as v1 with each table node decoded once."""
        if not isinstance(data, dict) or data.get("schema") != COMPACT_MAP_SCHEMA:
            return super().from_dict(data)
        memo: dict = {}
        return decode(cls, _expanded(data, memo), "", memo)


COMPACT_MAP_SCHEMA = "langmap.map.compact/1"


def _encoded_once() -> Callable[[MapNode], str]:
    """A node's JSON text, encoded once per node object for the lifetime of the returned function."""
    texts: dict[int, tuple[MapNode, str]] = {}

    def text(node: MapNode) -> str:
        hit = texts.get(id(node))
        if hit is None:
            hit = texts[id(node)] = (node, dumps(encode(node)))   # holding the node keeps its id unique
        return hit[1]
    return text


def _expanded(data: dict, memo: dict) -> dict:
    """A compact distribution as the v1 object: each particle's indices replaced by the table's
    node objects (decoded into `memo` first, so the v1 decoding finds them there)."""
    if "nodes" not in data:
        raise WireError("nodes", "is required")
    table = data["nodes"]
    decode(list[MapNode], table, "nodes", memo)
    particles = data.get("particles", [])
    out = {k: v for k, v in data.items() if k not in ("schema", "nodes")}
    if not isinstance(particles, list) or len(particles) > MAX_LIST:
        return out                                    # the v1 decoding names what is wrong
    expanded = []
    for i, particle in enumerate(particles):
        refs = particle.get("nodes") if isinstance(particle, dict) else None
        if isinstance(refs, list) and len(refs) <= MAX_LIST:
            for k, ref in enumerate(refs):
                if type(ref) is not int or not 0 <= ref < len(table):
                    raise WireError(f"particles[{i}].nodes[{k}]",
                                    f"must be an index into nodes (0 to {len(table) - 1}), got {ref!r}")
            particle = {**particle, "nodes": [table[ref] for ref in refs]}
        expanded.append(particle)
    out["particles"] = expanded
    return out


# ---------------------------------------------------------------- policy

@dataclass
class Action(Message):
    """The policy's chosen step (thesis Eq. 3.11)."""

    SCHEMA = "langmap.action/1"
    command_id: Optional[str]
    sdc_index: int
    kind: Literal["explore", "backtrack", "stop"]
    target: Optional[str] = None
    path: list[str] = field(default_factory=list)
    landmark: Optional[str] = None
    cost: float = 0.0

    def validate(self) -> None:
        _need(self.kind == "stop" or self.target is not None, "target", "a move needs a target place")


# ---------------------------------------------------------------- status and errors

@dataclass
class Status(Message):
    SCHEMA = "langmap.status/1"
    component: str
    event: str
    stamp: float
    detail: dict[str, Any] = field(default_factory=dict)


@dataclass
class ErrorReport(Message):
    """A rejected input: which message (key), which field, why."""

    SCHEMA = "langmap.error/1"
    component: str
    key: str
    field: str
    reason: str
    stamp: float
    excerpt: str = ""
