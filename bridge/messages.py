"""Message schemas of the wire contract (docs/architecture.md, the wire).

Each top-level message is a dataclass with a schema tag; `Cls.from_json(payload)`
validates (types, required fields, finite numbers, sizes, cross-references) and raises
`WireError` naming the field; `obj.to_json()` encodes. Unknown fields are ignored so
that peers may add fields without breaking older readers.
"""

from __future__ import annotations

import base64
import functools
import itertools
import math
import operator
import typing
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Literal, Optional

from .names import Ident, Label, RobotId, is_ident, is_label
from .schema import (MAX_LIST, Message, WireError, decode, dumps, dumps_fields, gc_paused, parse_json,
                     schema_of)


class _Numpy:
    """numpy, imported on first use: `langmap say` and `langmap parse` never need it, and
    importing it was a third of their start-up."""

    def __getattr__(self, name: str):
        import numpy

        value = getattr(numpy, name)
        setattr(self, name, value)  # later lookups are plain attribute reads
        return value


np = _Numpy()

MAX_DIRECTION_CHARS = 2000
MAX_ORDINAL = 100          # "the 100th door": beyond that it is not a count a person gives
MAX_DISTANCE_M = 10_000.0  # a clause's distance, metres or counted things
MAX_CONSTRAINTS = 16       # path constraints per clause
MAX_VERIFICATIONS = 16     # remarks that confirm one clause
MAX_UTTERANCE_SEQ = 1000   # utterances that add to one command: a conversation, not a stream
MAX_COORDINATE = 1e6       # metres: a map estimate beyond 1000 km is not a building's
MAX_VARIANCE = 1e12        # m²: a standard deviation of 1000 km says "unknown" well enough
MIN_VARIANCE = 1e-12       # m²: round-off allowed on a singular covariance's determinant
PSD_TOLERANCE = 1e-9

Point = tuple[float, float]
Segment = tuple[float, float, float, float]
Cov2 = tuple[tuple[float, float], tuple[float, float]]


def _need(ok: bool, field_name: str, reason: str) -> None:
    if not ok:
        raise WireError(field_name, reason)


def _positive(values, field_name: str, count: int) -> None:
    _need(len(values) == count, field_name, f"must have {count} entries, got {len(values)}")
    for i, v in enumerate(values):
        _need(v > 0, f"{field_name}[{i}]", f"must be positive, got {v}")


def _covariance(cov, field_name: str) -> None:
    """Square, non-negative variances, symmetric, bounded and positive semi-definite: a consumer
    takes square roots and inverses of it (field names formatted only for a fault: a distribution
    checks thousands)."""
    n = len(cov)
    for i, row in enumerate(cov):
        if len(row) != n:
            raise WireError(f"{field_name}[{i}]", f"must have {n} entries")
    for i in range(n):
        if not cov[i][i] >= 0:
            raise WireError(f"{field_name}[{i}][{i}]", "a variance must not be negative")
        if not cov[i][i] <= MAX_VARIANCE:
            raise WireError(f"{field_name}[{i}][{i}]", f"a variance must be at most {MAX_VARIANCE:g} m²")
        for j in range(i):
            if not math.isclose(cov[i][j], cov[j][i], rel_tol=1e-6, abs_tol=1e-9):
                raise WireError(f"{field_name}[{i}][{j}]", "covariance must be symmetric")
    if not _semidefinite(cov):
        raise WireError(field_name, "covariance must be positive semi-definite")


def _semidefinite(cov) -> bool:
    """Within round-off: a 2×2 by its determinant (the common case, no numpy), else by eigenvalues."""
    if len(cov) == 2:
        (a, b), (c, d) = cov
        return b * c <= a * d * (1 + PSD_TOLERANCE) + PSD_TOLERANCE * MIN_VARIANCE
    eig = np.linalg.eigvalsh(np.asarray(cov, dtype=float))
    return bool(eig.min() >= -PSD_TOLERANCE * max(1.0, float(np.abs(eig).max())))


def _coordinates(values, field_name: str) -> None:
    for i, v in enumerate(values):
        if not abs(v) <= MAX_COORDINATE:
            raise WireError(f"{field_name}[{i}]", f"|{v:g}| exceeds the {MAX_COORDINATE:g} m limit")


# ---------------------------------------------------------------- command

@dataclass
class Command(Message):
    """A direction from a user: a Zenoh put of plain UTF-8 text or of this JSON."""

    SCHEMA = "langmap.command/1"
    text: str
    id: Optional[Ident] = None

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

    label: Label
    x: float
    y: float
    sigma: list[float] = field(default_factory=lambda: [0.2, 0.2])

    def validate(self) -> None:
        _positive(self.sigma, "sigma", 2)


@dataclass
class RegionObservation:
    """The region the robot is in; `transition` is true on the step it entered it."""

    label: Label
    transition: bool = False
    extent: Optional[list[Point]] = None  # polygon, robot frame

    def validate(self) -> None:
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
    id: Ident
    x: float
    y: float
    frontier: bool = False


@dataclass
class Places:
    """A place-graph update: the place reached and the known places/edges around it."""

    visited: Optional[Ident] = None
    nodes: list[PlaceNode] = field(default_factory=list)
    edges: list[tuple[Ident, Ident]] = field(default_factory=list)

    def validate(self) -> None:
        """Ids unique, edges between two known places, each (a, b) listed once: a graph a planner
        can search (an edge listed both ways, (a, b) and (b, a), is one undirected edge)."""
        ids = [n.id for n in self.nodes]
        known = set(ids)
        _need(len(known) == len(ids), "nodes", "place ids must be unique")
        _need(self.visited is None or self.visited in known, "visited",
              f"place {self.visited!r} is not among the nodes")
        seen: dict[tuple[str, str], int] = {}
        for i, (a, b) in enumerate(self.edges):
            for end in (a, b):
                _need(end in known, f"edges[{i}]", f"unknown place {end!r}")
            _need(a != b, f"edges[{i}]", f"an edge must join two places, got {a!r} twice")
            first = seen.setdefault((a, b), i)
            _need(first == i, f"edges[{i}]", f"repeats edges[{first}] ({a!r}, {b!r})")


@dataclass
class Observation(Message):
    """What the robot sensed after a move (docs/architecture.md, the follow loop)."""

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
    ref: Ident
    label: Label
    kind: Literal["object", "region"] = "object"


@dataclass
class Relation:
    relation: Label
    figure: Ident
    ground: Optional[Ident] = None  # a goal-only relation ("to the hydrant") has no ground


OTHER_THAN = "other than"   # a map edge (goal, rejected, OTHER_THAN): the goal is not the rejected node


@dataclass
class Reject:
    """What a correction says the goal is not: the `label` instance the robot was heading to,
    the one nearest `place` (the place the policy's action targets, or where it stopped)."""

    label: Label
    place: Ident


@dataclass
class Annotations(Message):
    """Entities and relations a direction implies (thesis §5.2); `seq` > 0 for a later utterance
    that adds to the same command (§9.3), `reject` for one that corrects what it heads to."""

    SCHEMA = "langmap.annotations/1"
    command_id: Ident
    entities: list[Entity] = field(default_factory=list)
    relations: list[Relation] = field(default_factory=list)
    seq: int = 0
    reject: Optional[Reject] = None

    def validate(self) -> None:
        _need(0 <= self.seq <= MAX_UTTERANCE_SEQ, "seq", f"must be an integer 0 (the command) to {MAX_UTTERANCE_SEQ}")
        _need(self.reject is None or self.seq > 0, "reject", "only a later utterance (seq > 0) corrects")
        refs = [e.ref for e in self.entities]
        _need(len(set(refs)) == len(refs), "entities", "entity refs must be unique")
        for i, r in enumerate(self.relations):
            _need(r.figure in refs, f"relations[{i}].figure", f"unknown entity ref {r.figure!r}")
            _need(r.ground is None or r.ground in refs, f"relations[{i}].ground",
                  f"unknown entity ref {r.ground!r}")


@dataclass
class Distance:
    """How far a clause goes: metres (`m`), or a count of things passed along the way."""

    value: float
    unit: Literal["m", "block", "segment", "intersection", "hall", "door", "place"]

    def validate(self) -> None:
        _need(0 < self.value <= MAX_DISTANCE_M, "value", f"must be in (0, {MAX_DISTANCE_M:g}]")


@dataclass
class PathConstraint:
    """What a clause's whole path must do or avoid ("staying left of the building", "don't
    go into the kitchen"; thesis Ch. 8 action constraints)."""

    relation: Label
    landmark: Optional[Label] = None
    side: Optional[Literal["left", "right"]] = None
    negated: bool = False


@dataclass
class Verification:
    """A remark that confirms a clause rather than moves it ("you'll pass a couch on your right",
    "the floor there is concrete"): the clause's path passes `landmark` (`past`), ends at it
    (`at`; beside it on `side`), ends in that region (`in`), or ends with it in view (`see`)."""

    relation: Literal["past", "at", "in", "see"]
    landmark: Label
    side: Optional[Literal["left", "right"]] = None


@dataclass
class SDC:
    """An extended spatial description clause (thesis §3.1, §5.1) with what people add to it:
    which instance (`ordinal`, -1 the last), how far, on which side, path constraints, a
    navigation mode (thesis Ch. 8), where to face at the end, and the remarks that confirm it
    (docs/contracts.md)."""

    verb: Optional[Label] = None
    relation: Optional[Label] = None
    landmark: Optional[Label] = None
    nav_relation: Optional[Label] = None
    nav_landmark: Optional[Label] = None
    ordinal: Optional[int] = None
    distance: Optional[Distance] = None
    side: Optional[Literal["left", "right"]] = None
    constraints: list[PathConstraint] = field(default_factory=list)
    mode: Optional[Literal["quickly", "covertly", "carefully"]] = None
    heading: Optional[Literal["left", "right", "back", "ahead"]] = None
    verifications: list[Verification] = field(default_factory=list)

    def validate(self) -> None:
        _need(self.ordinal is None or self.ordinal == -1 or 1 <= self.ordinal <= MAX_ORDINAL, "ordinal",
              f"must be -1 (the last) or 1..{MAX_ORDINAL}")
        _need(len(self.constraints) <= MAX_CONSTRAINTS, "constraints", f"at most {MAX_CONSTRAINTS} per clause")
        _need(len(self.verifications) <= MAX_VERIFICATIONS, "verifications",
              f"at most {MAX_VERIFICATIONS} per clause")


@dataclass
class Constraint:
    """One constraint of a behavior: where the path goes or ends, relative to what."""

    kind: Literal["path", "goal", "heading"]
    relation: Optional[Label] = None
    landmark: Optional[Label] = None


@dataclass
class Behavior:
    sdc_index: int
    action: Label
    constraints: list[Constraint] = field(default_factory=list)


UtteranceKind = Literal["command", "addition", "correction", "answer"]


@dataclass
class Parse(Message):
    """The language peer's reading of an utterance: a new `command`, or one that adds to the
    running command (`addition`, `correction`, `answer`: same `command_id`, annotations `seq` > 0).
    `control` is what a correction asks of the robot at once: `stop` halts, `back` backtracks."""

    SCHEMA = "langmap.parse/1"
    command_id: Ident
    text: str
    sdcs: list[SDC]
    annotations: Annotations
    behaviors: list[Behavior] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    kind: UtteranceKind = "command"
    control: Optional[Literal["stop", "back"]] = None

    def validate(self) -> None:
        _need(self.annotations.command_id == self.command_id, "annotations.command_id",
              f"must be the parse's command_id {self.command_id!r}")
        if self.kind == "command":
            _need(self.annotations.seq == 0, "annotations.seq", "a command's annotations have seq 0")
            _need(self.control is None, "control", "only a correction stops or backtracks")
        else:
            _need(self.annotations.seq > 0, "annotations.seq", f"an {self.kind} adds to a command: seq must be > 0")
            _need(self.control is None or self.kind == "correction", "control",
                  "only a correction stops or backtracks")


# ---------------------------------------------------------------- map distribution

@dataclass
class MapNode:
    id: Ident
    kind: Literal["object", "region"]
    label: Label
    status: Literal["observed", "hypothesized"]
    mean: Point
    cov: Cov2
    extent: Optional[list[Point]] = None  # region polygon, map frame

    def validate(self) -> None:
        _coordinates(self.mean, "mean")
        _covariance(self.cov, "cov")
        for i, point in enumerate(self.extent or ()):
            _coordinates(point, f"extent[{i}]")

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

    @classmethod
    def from_wire_key(cls, key: tuple) -> Optional["MapNode"]:
        """The node a `wire_key` stands for when it is plainly valid; None when any field needs
        the generic decoder's look (which then names the fault)."""
        id_, kind, label, status, *numbers, points = key
        literals = _node_literals()
        if not (type(id_) is str and type(label) is str and is_ident(id_) and is_label(label)
                and kind in literals["kind"] and status in literals["status"]
                and not set(map(type, numbers)) - _NUMBER_TYPES
                and (points is None or len(points) <= MAX_LIST)):
            return None
        try:
            if not math.isfinite(sum(numbers) + (0.0 if points is None else sum(itertools.chain.from_iterable(points)))):
                return None
        except OverflowError:
            return None
        m0, m1, c00, c01, c10, c11 = map(float, numbers)
        node = cls(id_, kind, label, status, (m0, m1), ((c00, c01), (c10, c11)),
                   None if points is None else [(float(x), float(y)) for x, y in points])
        try:
            node.validate()
        except WireError:
            return None
        return node


@functools.cache
def _node_literals() -> dict[str, tuple]:
    """The values a node's Literal fields allow (empty for its other fields)."""
    return {name: typing.get_args(hint) if typing.get_origin(hint) is Literal else ()
            for name, hint, _ in schema_of(MapNode)}


_NUMBER_TYPES = {int, float}          # never bool: True == 1 would merge a bad node into a good one
_KEY_TYPES = _NUMBER_TYPES | {str}


@dataclass
class Particle:
    weight: float
    nodes: list[MapNode] = field(default_factory=list)
    edges: list[tuple[Ident, Ident, Label]] = field(default_factory=list)  # (figure, ground, relation)

    def validate(self) -> None:
        _need(self.weight >= 0, "weight", "must not be negative")


@dataclass
class RobotEstimate:
    x: float
    y: float
    theta: float
    cov: list[list[float]] = field(default_factory=lambda: [[0.0] * 3 for _ in range(3)])

    def validate(self) -> None:
        for name in ("x", "y"):   # each named: a report must say which coordinate is wrong
            value = getattr(self, name)
            _need(abs(value) <= MAX_COORDINATE, name, f"|{value:g}| exceeds the {MAX_COORDINATE:g} m limit")
        _need(abs(self.theta) <= MAX_COORDINATE, "theta", f"must be within ±{MAX_COORDINATE:g} radians")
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
    command_id: Optional[Ident] = None
    annotation_seq: int = 0     # the last utterance of `command_id` folded (0: the command itself)

    def validate(self) -> None:
        """Besides each part's own checks: a distribution has at least one particle and its
        weights sum to 1 (a policy has nothing to decide on otherwise), seqs are not negative."""
        _need(self.seq >= 0, "seq", "must not be negative")
        _need(self.observation_seq >= -1, "observation_seq", "must be -1 (none folded yet) or a seq")
        _need(0 <= self.annotation_seq <= MAX_UTTERANCE_SEQ, "annotation_seq", f"must be 0 to {MAX_UTTERANCE_SEQ}")
        _need(bool(self.particles), "particles", "a distribution needs at least one particle")
        _need(0 <= self.ess <= len(self.particles) * (1 + 1e-6), "ess",
              f"must be between 0 and the {len(self.particles)} particles, got {self.ess:g}")
        total = sum(p.weight for p in self.particles)
        _need(abs(total - 1.0) < 1e-6, "particles", f"weights must sum to 1, got {total}")

    # The JSON is assembled from one text per node, so a node shared by many particles (the
    # mapper shares a Track's views; a decoded distribution shares interned nodes) is encoded
    # once, and the mapper can hand in the texts it keeps with its views (`node_json`).

    def to_json(self, node_json: Optional[Callable[[MapNode], str]] = None) -> str:
        """`langmap.map/1`: every particle lists its nodes in full (the stream's shape)."""
        node_json = node_json or NodeTexts()
        with gc_paused:
            particles = [dumps_fields((), p, {"nodes": "[" + ",".join(map(node_json, p.nodes)) + "]"})
                         for p in self.particles]
            return dumps_fields([("schema", dumps(self.SCHEMA))], self, {"particles": "[" + ",".join(particles) + "]"})

    def to_compact_json(self) -> str:
        """`langmap.map.compact/1` (docs/contracts.md): each distinct node object once, as columns
        of a node table; a particle's `nodes` are indices into it. Decodes to an equal distribution."""
        nodes = [n for p in self.particles for n in p.nodes]     # alive through the call: ids stay theirs
        by_id = dict(zip(map(id, nodes), nodes))
        index = {key: i for i, key in enumerate(by_id)}
        with gc_paused:
            particles = [dumps_fields((), p, {"nodes": dumps(list(map(index.__getitem__, map(id, p.nodes))))})
                         for p in self.particles]
            return dumps_fields([("schema", dumps(COMPACT_MAP_SCHEMA)),
                                 ("nodes", dumps(_node_columns(list(by_id.values()))))],
                                self, {"particles": "[" + ",".join(particles) + "]"})

    @classmethod
    def from_dict(cls, data: Any) -> "MapDistribution":
        """Either encoding: v1, or compact (checked as v1 is, faults named `nodes[j].<field>`,
        `particles[i].nodes[k]`)."""
        with gc_paused:
            if not isinstance(data, dict) or data.get("schema") != COMPACT_MAP_SCHEMA:
                return super().from_dict(data)
            return cls._from_compact(data)

    @classmethod
    def from_json(cls, payload: bytes | str) -> "MapDistribution":
        with gc_paused:
            return cls.from_dict(parse_json(payload))

    @classmethod
    def _from_compact(cls, data: dict) -> "MapDistribution":
        if "nodes" not in data:
            raise WireError("nodes", "is required")
        table = _node_table(data["nodes"])
        particles = data.get("particles", [])
        if not isinstance(particles, list) or len(particles) > MAX_LIST:
            decode(list[Particle], particles, "particles")     # names the fault
        particles = [_particle_of(p, f"particles[{i}]", table) for i, p in enumerate(particles)]
        return decode(cls, {**{k: v for k, v in data.items() if k not in ("schema", "nodes")}, "particles": particles})


class NodeTexts:
    """A node's JSON text, encoded once per node object (`texts(node)`). `renewed()` starts the
    next round keeping only the texts asked for in this one, so a holder (the mapper, across its
    updates) reuses texts without keeping dead nodes. Entries hold their node, so an id stays its."""

    def __init__(self, previous: Optional[dict] = None):
        self._previous = previous or {}
        self._texts: dict[int, tuple[MapNode, str]] = {}

    def __call__(self, node: MapNode) -> str:
        hit = self._texts.get(id(node))
        if hit is None:
            hit = self._texts[id(node)] = self._previous.get(id(node)) or (node, dumps(node))
        return hit[1]

    def renewed(self) -> "NodeTexts":
        return NodeTexts(self._texts)

    def __reduce__(self):   # ids mean nothing in another process: unpickle empty
        return (NodeTexts, ())


# ---------------------------------------------------------------- the compact map encoding
# JSON parsing and per-field checks cost microseconds per node, and a distribution holds a few
# thousand: the compact form carries the node table as columns, its numbers as base64 float64,
# checked at once with numpy; a node those checks doubt is decoded alone by the v1 decoder, so
# a fault is named exactly as v1 names it (`nodes[j].mean[0]: must be a finite number`).

COMPACT_MAP_SCHEMA = "langmap.map.compact/1"
_TEXT_COLUMNS = ("id", "kind", "label", "status")
_TEXT_GRAMMAR = {"id": is_ident, "label": is_label}   # the other text columns are Literals


def _float_column(values: Iterable[float], name: str) -> str:
    arr = np.fromiter(values, dtype="<f8")
    if not np.isfinite(arr).all():
        raise WireError("", f"refusing to encode a non-finite number in the nodes' {name}")
    return base64.b64encode(arr.tobytes()).decode("ascii")


def _node_columns(table: list[MapNode]) -> dict:
    flat = itertools.chain.from_iterable
    extents = list(map(operator.attrgetter("extent"), table))
    columns = {name: list(map(operator.attrgetter(name), table)) for name in _TEXT_COLUMNS}
    columns["mean"] = _float_column(flat(map(operator.attrgetter("mean"), table)), "mean")
    columns["cov"] = _float_column(flat(flat(map(operator.attrgetter("cov"), table))), "cov")
    columns["extent"] = [-1 if e is None else len(e) for e in extents]         # points per node, -1: none
    columns["extent_points"] = _float_column(flat(flat(filter(None, extents))), "extent")
    return columns


def _floats_of(columns: dict, name: str, count: int) -> np.ndarray:
    raw = columns.get(name)
    if not isinstance(raw, str):
        raise WireError(f"nodes.{name}", "must be a base64 string of float64 values")
    try:
        data = base64.b64decode(raw, validate=True)
    except ValueError:
        raise WireError(f"nodes.{name}", "is not valid base64") from None
    if len(data) != 8 * count:
        raise WireError(f"nodes.{name}", f"must hold {count} float64 values, got {len(data)} bytes")
    return np.frombuffer(data, dtype="<f8")


def _column_doubts(values: list, ok: Callable[[Any], bool], whole: Callable[[list], bool]) -> np.ndarray:
    """Per entry, whether it may be invalid: none when `whole(values)` vouches for the column."""
    if whole(values):
        return np.zeros(len(values), dtype=bool)
    return np.array([not ok(v) for v in values], dtype=bool)


def _node_table(columns: Any) -> list[MapNode]:
    """The compact node table as MapNodes, checked as `decode(MapNode)` checks each."""
    if not isinstance(columns, dict):
        raise WireError("nodes", f"must be an object of columns, got {type(columns).__name__}")
    text = {}
    for name in _TEXT_COLUMNS + ("extent",):
        if not isinstance(columns.get(name), list):
            raise WireError(f"nodes.{name}", "must be a list, one entry per node")
        text[name] = columns[name]
    n = len(text["id"])
    if n > MAX_LIST:
        raise WireError("nodes.id", f"has {n} items, more than the {MAX_LIST} allowed")
    for name, values in text.items():
        if len(values) != n:
            raise WireError(f"nodes.{name}", f"has {len(values)} entries for {n} nodes")
    counts = text.pop("extent")
    if counts and not (set(map(type, counts)) == {int} and min(counts) >= -1 and max(counts) <= MAX_LIST):
        j = next(j for j, c in enumerate(counts) if type(c) is not int or not -1 <= c <= MAX_LIST)
        raise WireError(f"nodes.extent[{j}]", f"must be a point count or -1 (no extent), got {counts[j]!r}")
    sizes = np.maximum(np.array(counts, dtype=np.int64), 0)
    mean = _floats_of(columns, "mean", 2 * n).reshape(n, 2)
    cov = _floats_of(columns, "cov", 4 * n).reshape(n, 2, 2)
    points = _floats_of(columns, "extent_points", 2 * int(sizes.sum())).reshape(-1, 2)

    doubt = np.zeros(n, dtype=bool)
    for name, values in text.items():
        ok = _TEXT_GRAMMAR.get(name) or functools.partial(operator.contains, _node_literals()[name])
        doubt |= _column_doubts(values, lambda v: type(v) is str and ok(v),
                                lambda vs: all(type(v) is str and ok(v) for v in set(vs)))
    c00, c01, c10, c11 = cov[:, 0, 0], cov[:, 0, 1], cov[:, 1, 0], cov[:, 1, 1]
    diff = np.abs(c10 - c01)   # math.isclose(c10, c01, rel_tol=1e-6, abs_tol=1e-9), as MapNode.validate asks
    with np.errstate(invalid="ignore", over="ignore"):   # NaN and inf compare False: doubted
        doubt |= ~((np.abs(mean) <= MAX_COORDINATE).all(axis=1)
                   & (c00 >= 0) & (c11 >= 0) & (c00 <= MAX_VARIANCE) & (c11 <= MAX_VARIANCE)
                   & ((diff <= np.abs(1e-6 * c10)) | (diff <= np.abs(1e-6 * c01)) | (diff <= 1e-9))
                   & (c01 * c10 <= c00 * c11 * (1 + PSD_TOLERANCE) + PSD_TOLERANCE * MIN_VARIANCE))
    bad_points = ~(np.abs(points) <= MAX_COORDINATE).all(axis=1)
    if bad_points.any():
        doubt[np.repeat(np.arange(n), sizes)[bad_points]] = True

    pts, ends = _pairs(points.ravel().tolist()), np.cumsum(sizes).tolist()
    extents: list = [None] * n
    for j in np.flatnonzero(np.array(counts, dtype=np.int64) >= 0).tolist():
        extents[j] = pts[ends[j] - counts[j]:ends[j]]
    nodes = list(map(MapNode, text["id"], text["kind"], text["label"], text["status"],
                     _pairs(mean.ravel().tolist()), _pairs(_pairs(cov.ravel().tolist())), extents))
    for j in np.flatnonzero(doubt).tolist():   # the v1 decoder names the fault, or finds none
        row = {name: values[j] for name, values in text.items()}
        row.update(mean=mean[j].tolist(), cov=cov[j].tolist(),
                   extent=None if extents[j] is None else [list(p) for p in extents[j]])
        nodes[j] = decode(MapNode, row, f"nodes[{j}]")
    return nodes


def _pairs(values: list) -> list[tuple]:
    """[a, b, c, d, ...] → [(a, b), (c, d), ...]"""
    return list(zip(values[0::2], values[1::2]))


def _particle_of(value: Any, path: str, table: list[MapNode]) -> Particle:
    """A compact particle: decoded as v1 without its nodes, which are indices into `table`."""
    if not isinstance(value, dict):
        return decode(Particle, value, path)                 # names the fault
    refs = value.get("nodes", [])
    particle = decode(Particle, {k: v for k, v in value.items() if k != "nodes"}, path)
    if not isinstance(refs, list) or len(refs) > MAX_LIST:
        decode(list[int], refs, f"{path}.nodes")             # names the fault
    if refs and not (set(map(type, refs)) == {int} and min(refs) >= 0 and max(refs) < len(table)):
        k = next(k for k, r in enumerate(refs) if type(r) is not int or not 0 <= r < len(table))
        raise WireError(f"{path}.nodes[{k}]", f"must be an index into nodes (0 to {len(table) - 1}), got {refs[k]!r}")
    particle.nodes = list(map(table.__getitem__, refs))
    return particle


# ---------------------------------------------------------------- policy

@dataclass
class Action(Message):
    """The policy's chosen step (thesis Eq. 3.11)."""

    SCHEMA = "langmap.action/1"
    command_id: Optional[Ident]
    sdc_index: int
    kind: Literal["explore", "backtrack", "stop"]
    target: Optional[Ident] = None
    path: list[Ident] = field(default_factory=list)
    landmark: Optional[Label] = None
    cost: float = 0.0
    final_heading: Optional[float] = None   # radians, map frame: turn in place after the move (None: keep)

    def validate(self) -> None:
        _need(self.sdc_index >= 0, "sdc_index", "must not be negative")
        _need(self.kind == "stop" or self.target is not None, "target", "a move needs a target place")
        _need(self.final_heading is None or abs(self.final_heading) <= 2 * math.pi, "final_heading",
              "must be within ±2π radians")


MAX_COSTMAP_CELLS = 1_000_000   # a 500 m square at 0.5 m
MAX_COSTMAP_SIDE = 4000
BLOCKED_COST = -1.0             # a cost-map cell the planner may not enter
COSTMAP_CHUNK = 4096            # base64 characters per chunk of a cost map (bridge.schema.MAX_STRING)


@dataclass
class CostMap(Message):
    """The cost map a constrained clause is planned on (thesis §8.1, Fig. 8.6), with the plan.

    `cost` is base64 of little-endian float32, row-major from the cell centred at (x0, y0), rows
    along +y: the expected cost per metre of each cell, or -1 where it is blocked; sent as chunks of
    at most `COSTMAP_CHUNK` characters (the wire's longest string), to be joined."""

    SCHEMA = "langmap.costmap/1"
    command_id: Optional[Ident]
    sdc_index: int
    terms: list[str]      # the clause's terms: base, mode:<mode>, constraint:[not ]<relation>
    x0: float
    y0: float
    cell: float
    nx: int
    ny: int
    cost: list[str]
    path: list[Point] = field(default_factory=list)
    goal: Optional[Point] = None

    def validate(self) -> None:
        _need(self.sdc_index >= 0, "sdc_index", "must not be negative")
        _need(len(self.terms) <= MAX_CONSTRAINTS + 2, "terms", f"at most {MAX_CONSTRAINTS + 2} terms")
        for i, term in enumerate(self.terms):
            kind, _, word = term.partition(":")
            _need(term == "base" or (kind in ("mode", "constraint") and is_label(word.removeprefix("not "))),
                  f"terms[{i}]", f"must be base, mode:<label> or constraint:[not ]<label>, got {term[:40]!r}")
        _need(0 < self.cell <= 100, "cell", "must be in (0, 100] metres")
        _need(1 <= self.nx <= MAX_COSTMAP_SIDE, "nx", f"must be 1..{MAX_COSTMAP_SIDE}")
        _need(1 <= self.ny <= MAX_COSTMAP_SIDE, "ny", f"must be 1..{MAX_COSTMAP_SIDE}")
        _need(self.nx * self.ny <= MAX_COSTMAP_CELLS, "nx", f"nx × ny must be at most {MAX_COSTMAP_CELLS}")
        _coordinates((self.x0, self.y0), "x0/y0")
        for i, q in enumerate(self.path):
            _coordinates(q, f"path[{i}]")
        if self.goal is not None:
            _coordinates(self.goal, "goal")
        values = self.values()
        _need(bool(np.isfinite(values).all()), "cost", "every cell must be a finite number")
        _need(bool(((values >= 0) | (values == BLOCKED_COST)).all()), "cost",
              f"a cell must cost at least 0, or {BLOCKED_COST:g} for blocked")

    def values(self) -> np.ndarray:
        """(ny, nx) float32 costs; WireError naming `cost` for bad base64 or the wrong size."""
        try:
            data = base64.b64decode("".join(self.cost), validate=True)
        except ValueError:
            raise WireError("cost", "is not valid base64") from None
        _need(len(data) == 4 * self.nx * self.ny, "cost",
              f"must hold nx × ny = {self.nx * self.ny} float32 values, got {len(data)} bytes")
        return np.frombuffer(data, dtype="<f4").reshape(self.ny, self.nx)

    @classmethod
    def of_grid(cls, command_id, sdc_index: int, terms, x0: float, y0: float, cell: float, cost: np.ndarray,
                path=(), goal=None) -> "CostMap":
        cost = np.asarray(cost, dtype="<f4")
        text = base64.b64encode(np.ascontiguousarray(cost).tobytes()).decode("ascii")
        return cls(command_id=command_id, sdc_index=sdc_index, terms=list(terms), x0=float(x0), y0=float(y0),
                   cell=float(cell), nx=int(cost.shape[1]), ny=int(cost.shape[0]),
                   cost=[text[i:i + COSTMAP_CHUNK] for i in range(0, len(text), COSTMAP_CHUNK)],
                   path=[(float(a), float(b)) for a, b in path],
                   goal=None if goal is None else (float(goal[0]), float(goal[1])))


# ---------------------------------------------------------------- dialogue

MAX_OPTIONS = 8            # a person weighs a handful of alternatives, not a list
MAX_QUESTION_CHARS = 500


@dataclass
class QuestionOption:
    """One alternative a question offers: a short `label`, a `description` generated from the map,
    the map nodes it stands for, and where it is (map frame; None for one not seen yet)."""

    label: str
    description: str
    node_ids: list[Ident] = field(default_factory=list)
    at: Optional[Point] = None

    def validate(self) -> None:
        _need(bool(self.label.strip()), "label", "must not be empty")
        _need(bool(self.description.strip()), "description", "must not be empty")
        if self.at is not None:
            _coordinates(self.at, "at")


@dataclass
class Question(Message):
    """The policy asks instead of moving when the words do not decide what a clause's landmark is."""

    SCHEMA = "langmap.question/1"
    command_id: Ident
    question_id: Ident
    text: str
    options: list[QuestionOption]
    sdc_index: int = 0

    def validate(self) -> None:
        _need(bool(self.text.strip()), "text", "must not be empty")
        _need(len(self.text) <= MAX_QUESTION_CHARS, "text", f"at most {MAX_QUESTION_CHARS} characters")
        _need(2 <= len(self.options) <= MAX_OPTIONS, "options", f"must offer 2 to {MAX_OPTIONS} alternatives")
        _need(self.sdc_index >= 0, "sdc_index", "must not be negative")


@dataclass
class Answer(Message):
    """A person's reply to a question, in their words; `command_id` may be left out (the question
    names it)."""

    SCHEMA = "langmap.answer/1"
    question_id: Ident
    text: str
    command_id: Optional[Ident] = None

    def validate(self) -> None:
        _need(bool(self.text.strip()), "text", "must not be empty")
        _need(len(self.text) <= MAX_DIRECTION_CHARS, "text",
              f"is {len(self.text)} characters, more than the {MAX_DIRECTION_CHARS} allowed")


# ---------------------------------------------------------------- status and errors

@dataclass
class Status(Message):
    SCHEMA = "langmap.status/1"
    component: RobotId
    event: Ident
    stamp: float
    detail: dict[str, Any] = field(default_factory=dict)


@dataclass
class ErrorReport(Message):
    """A rejected input: which message (key), which field, why."""

    SCHEMA = "langmap.error/1"
    component: RobotId
    key: str
    field: str
    reason: str
    stamp: float
    excerpt: str = ""
