"""Hypothesis strategies that build valid instances of every wire message."""

import math

import numpy as np
from hypothesis import strategies as st

from bridge import messages as m
from bridge.names import is_label

finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6)
positive = st.floats(min_value=1e-6, max_value=1e3, allow_nan=False)
_alnum = st.characters(categories=["L", "Nd"])
label = st.builds(lambda first, rest: first + rest, _alnum,   # the label grammar (bridge/names.py)
                  st.text(st.one_of(_alnum, st.sampled_from(" -_'\u2019"), st.characters(categories=["Mn"])),
                          max_size=19)).filter(is_label)
ident = st.from_regex(r"[a-z0-9][a-z0-9_.:-]{0,7}", fullmatch=True)
maybe_label = st.none() | label


@st.composite
def covariance(draw, n=2):
    diag = [draw(positive) for _ in range(n)]
    off = draw(st.floats(min_value=-0.5, max_value=0.5))
    rows = [[diag[i] if i == j else off * min(diag) for j in range(n)] for i in range(n)]
    return tuple(tuple(r) for r in rows) if n == 2 else rows


@st.composite
def places(draw):
    ids = draw(st.lists(ident, min_size=0, max_size=6, unique=True))
    nodes = [m.PlaceNode(id=i, x=draw(finite), y=draw(finite), frontier=draw(st.booleans())) for i in ids]
    pairs = [(a, b) for a in ids for b in ids if a != b]    # no self-loops, each edge once
    edges = draw(st.lists(st.sampled_from(pairs), max_size=5, unique=True)) if pairs else []
    visited = draw(st.sampled_from(ids)) if ids and draw(st.booleans()) else None
    return m.Places(visited=visited, nodes=nodes, edges=edges)


detections = st.builds(m.Detection, label=label, x=finite, y=finite, sigma=st.lists(positive, min_size=2, max_size=2))
odometry = st.builds(m.Odometry, dx=finite, dy=finite, dtheta=finite, sigma=st.lists(positive, min_size=3, max_size=3))
point = st.tuples(finite, finite)
region = st.builds(m.RegionObservation, label=label, transition=st.booleans(),
                   extent=st.none() | st.lists(point, min_size=3, max_size=6))
sensor = st.builds(m.Sensor, range=positive, fov=st.floats(min_value=0.01, max_value=6.28))

observation = st.builds(
    m.Observation, seq=st.integers(0, 2**40), stamp=finite, odometry=odometry,
    detections=st.lists(detections, max_size=4), region=st.none() | region, sensor=st.none() | sensor,
    occluders=st.none() | st.lists(st.tuples(finite, finite, finite, finite), max_size=3),
    places=st.none() | places())


@st.composite
def annotations(draw, command_id=None, seq=None):
    refs = draw(st.lists(ident, max_size=4, unique=True))
    entities = [m.Entity(ref=r, label=draw(label), kind=draw(st.sampled_from(["object", "region"]))) for r in refs]
    relations = [m.Relation(relation=draw(label), figure=draw(st.sampled_from(refs)),
                            ground=draw(st.none() | st.sampled_from(refs)))
                 for _ in range(draw(st.integers(0, 3)))] if refs else []
    seq = draw(st.integers(0, m.MAX_UTTERANCE_SEQ)) if seq is None else seq
    reject = draw(st.none() | st.builds(m.Reject, label=label, place=ident)) if seq > 0 else None
    return m.Annotations(command_id=command_id or draw(ident), entities=entities, relations=relations,
                         seq=seq, reject=reject)


side = st.none() | st.sampled_from(["left", "right"])
distance = st.builds(m.Distance, value=st.floats(min_value=0.01, max_value=m.MAX_DISTANCE_M),
                     unit=st.sampled_from(["m", "block", "segment", "intersection", "hall", "door", "place"]))
path_constraint = st.builds(m.PathConstraint, relation=label, landmark=maybe_label, side=side, negated=st.booleans())
sdc = st.builds(m.SDC, verb=maybe_label, relation=maybe_label, landmark=maybe_label,
                nav_relation=maybe_label, nav_landmark=maybe_label,
                ordinal=st.none() | st.just(-1) | st.integers(1, m.MAX_ORDINAL), distance=st.none() | distance,
                side=side, constraints=st.lists(path_constraint, max_size=2),
                mode=st.none() | st.sampled_from(["quickly", "covertly", "carefully"]),
                heading=st.none() | st.sampled_from(["left", "right", "back", "ahead"]))
behavior = st.builds(m.Behavior, sdc_index=st.integers(0, 10), action=label,
                     constraints=st.lists(st.builds(m.Constraint, kind=st.sampled_from(["path", "goal", "heading"]),
                                                    relation=maybe_label, landmark=maybe_label), max_size=2))
@st.composite
def parse_message(draw):
    command_id = draw(ident)
    kind = draw(st.sampled_from(["command", "addition", "correction", "answer"]))
    seq = 0 if kind == "command" else draw(st.integers(1, m.MAX_UTTERANCE_SEQ))
    control = draw(st.none() | st.sampled_from(["stop", "back"])) if kind == "correction" else None
    return m.Parse(command_id=command_id, text=draw(label), sdcs=draw(st.lists(sdc, max_size=4)),
                   annotations=draw(annotations(command_id, seq)), behaviors=draw(st.lists(behavior, max_size=3)),
                   warnings=draw(st.lists(label, max_size=2)), kind=kind, control=control)


parse = parse_message()

map_node = st.builds(m.MapNode, id=ident, kind=st.sampled_from(["object", "region"]), label=label,
                     status=st.sampled_from(["observed", "hypothesized"]), mean=point, cov=covariance(),
                     extent=st.none() | st.lists(point, min_size=3, max_size=5))


@st.composite
def map_distribution(draw):
    raw = draw(st.lists(st.floats(min_value=0.01, max_value=1.0), min_size=1, max_size=4))
    total = sum(raw)
    particles = [m.Particle(weight=w / total, nodes=draw(st.lists(map_node, max_size=3)),
                            edges=draw(st.lists(st.tuples(ident, ident, label), max_size=2))) for w in raw]
    # make the weights sum to exactly 1 after float rounding
    particles[-1].weight = max(0.0, 1.0 - sum(p.weight for p in particles[:-1]))
    robot = m.RobotEstimate(x=draw(finite), y=draw(finite), theta=draw(finite), cov=draw(covariance(3)))
    return m.MapDistribution(seq=draw(st.integers(0, 2**40)), observation_seq=draw(st.integers(0, 2**40)),
                             stamp=draw(finite), ess=draw(st.floats(min_value=0, max_value=len(raw))), robot=robot,
                             places=draw(places()), particles=particles, command_id=draw(st.none() | ident),
                             annotation_seq=draw(st.integers(0, m.MAX_UTTERANCE_SEQ)))


action = st.builds(m.Action, command_id=st.none() | ident, sdc_index=st.integers(0, 10),
                   kind=st.sampled_from(["explore", "backtrack"]), target=ident,
                   path=st.lists(ident, max_size=5), landmark=maybe_label, cost=finite,
                   final_heading=st.none() | st.floats(min_value=-math.pi, max_value=math.pi)) | \
    st.builds(m.Action, command_id=st.none() | ident, sdc_index=st.integers(0, 10), kind=st.just("stop"),
              target=st.none(), cost=finite, final_heading=st.none() | st.floats(min_value=-math.pi, max_value=math.pi))
command = st.builds(m.Command, text=label, id=st.none() | ident)
robot_id = st.from_regex(r"[a-z0-9][a-z0-9_-]{0,7}", fullmatch=True)
status = st.builds(m.Status, component=robot_id, event=ident, stamp=finite,
                   detail=st.dictionaries(ident, st.integers() | label | st.booleans(), max_size=3))
error_report = st.builds(m.ErrorReport, component=robot_id, key=label, field=label, reason=label, stamp=finite,
                         excerpt=st.text(max_size=30))



@st.composite
def costmap(draw):
    ny, nx = draw(st.integers(1, 6)), draw(st.integers(1, 6))
    cost = draw(st.lists(st.just(m.BLOCKED_COST) | st.floats(0.0, 1e6, width=32), min_size=nx * ny, max_size=nx * ny))
    term = st.just("base") | label.map(lambda w: f"mode:{w}") | label.map(lambda w: f"constraint:not {w}")
    point = st.tuples(finite, finite)
    return m.CostMap.of_grid(draw(st.none() | ident), draw(st.integers(0, 10)), draw(st.lists(term, max_size=4)),
                             draw(finite), draw(finite), draw(st.floats(0.01, 100.0)),
                             np.asarray(cost, dtype=float).reshape(ny, nx), draw(st.lists(point, max_size=4)),
                             draw(st.none() | point))


option = st.builds(m.QuestionOption, label=label, description=label, node_ids=st.lists(ident, max_size=3),
                   at=st.none() | st.tuples(finite, finite))
question = st.builds(m.Question, command_id=ident, question_id=ident, text=label,
                     options=st.lists(option, min_size=2, max_size=m.MAX_OPTIONS), sdc_index=st.integers(0, 10))
answer = st.builds(m.Answer, question_id=ident, text=label, command_id=st.none() | ident)

ALL = {m.Command: command, m.Observation: observation, m.Annotations: annotations(), m.Parse: parse,
       m.MapDistribution: map_distribution(), m.Action: action, m.Status: status, m.ErrorReport: error_report,
       m.CostMap: costmap(), m.Question: question, m.Answer: answer}
