"""Expert recovery, hinge-loss learning and DAgger on a tiny corpus of hand-made maps."""

import numpy as np
import pytest

from bridge.messages import SDC, MapDistribution, MapNode, Particle, PlaceNode, Places, RobotEstimate
from policy.decision import Policy
from policy.learning.expert import Expert
from policy.learning.dagger import Learner, Outcome, dagger, make_example
from policy.model import Model, word_keys
from test_policy_core import EXACT

# A plus-shaped junction: start s facing +x, corridor to j, arms left (+y), right (−y), ahead (+x).
PLACES = {"s": (0, 0), "a": (1, 0), "j": (2, 0), "l1": (2, 1), "l2": (2, 2), "r1": (2, -1), "r2": (2, -2),
          "f1": (3, 0), "f2": (4, 0)}
EDGES = [("s", "a"), ("a", "j"), ("j", "l1"), ("l1", "l2"), ("j", "r1"), ("r1", "r2"), ("j", "f1"), ("f1", "f2")]
ARM_END = {"left": "l2", "right": "r2", "ahead": "f2"}
ROUTE = {"left": ["s", "a", "j", "l1", "l2"], "right": ["s", "a", "j", "r1", "r2"],
         "ahead": ["s", "a", "j", "f1", "f2"]}


class KnownMap:
    """A fully observed map (one particle) in which the robot moves along the place graph."""

    def __init__(self, objects):
        self.objects = objects          # {label: arm}
        self.place = "s"
        self.theta = 0.0

    def distribution(self):
        nodes = [PlaceNode(p, x, y, frontier=False) for p, (x, y) in PLACES.items()]
        objs = []
        for label, arm in self.objects.items():
            x, y = PLACES[ARM_END[arm]]
            dx, dy = {"left": (0, 0.6), "right": (0, -0.6), "ahead": (0.6, 0)}[arm]
            objs.append(MapNode(label, "object", label, "observed", (x + dx, y + dy), ((0.01, 0), (0, 0.01))))
        x, y = PLACES[self.place]
        return MapDistribution(seq=0, observation_seq=0, stamp=0.0, ess=1.0, robot=RobotEstimate(x, y, self.theta),
                               places=Places(self.place, nodes, EDGES), particles=[Particle(1.0, objs)],
                               command_id="tiny")

    def move(self, path):
        (x0, y0), (x1, y1) = PLACES[path[-2]], PLACES[path[-1]]
        self.theta = float(np.arctan2(y1 - y0, x1 - x0))
        self.place = path[-1]


def follow(policy, sdc, objects, expert=None, follow_expert=False, examples=None, rng=None, max_steps=6):
    """Algorithm 1 on a KnownMap; with an expert, record DAgger examples. Returns (end place, stopped, wrong)."""
    world = KnownMap(objects)
    policy.reset()
    wrong = 0
    for _ in range(max_steps):
        d = world.distribution()
        decision = policy.evaluate([sdc], 0, d)
        chosen = decision.chosen
        if expert is not None:
            expert.visit(world.place)
            known = {c.target for c in decision.candidates if c.target} | {world.place}
            index = expert.choose(decision.candidates, world.place, known)
            examples.append(make_example(decision, index, rng, 48, recovery=not expert.on_path(world.place)))
            wrong += int(index != chosen)
            if follow_expert:
                chosen = index
        c = decision.candidates[chosen]
        if c.kind == "stop":
            return world.place, True, wrong
        world.move(c.path)
    return world.place, False, wrong


TRAIN = [("turn right", "right", "chair", {"chair": "right", "lamp": "left"}),
         ("turn left", "left", "lamp", {"chair": "right", "lamp": "left"}),
         ("turn right", "right", "plant", {"plant": "right", "chair": "left", "lamp": "ahead"}),
         ("turn left", "left", "chair", {"plant": "right", "chair": "left"}),
         ("go straight", "ahead", "lamp", {"lamp": "ahead", "plant": "left"}),
         ("turn right", "right", "lamp", {"lamp": "right", "plant": "ahead", "chair": "left"})]


def tiny_model():
    keys = sorted({k for verb, _, lm, _ in TRAIN for k in word_keys(SDC(verb=verb, relation="to", landmark=lm))})
    return Model(EXACT.names, keys)


def test_expert_recovers_from_a_divergence():
    expert = Expert(ROUTE["right"], "chair")
    for place in ["s", "a", "j", "l1"]:             # the robot turned left by mistake
        expert.visit(place)
    assert expert.progress == 2 and not expert.on_path("l1")
    assert expert.target("l1", set(PLACES)) == "r2"
    # only what the robot has seen: it must come back to the junction first
    assert expert.target("l1", {"s", "a", "j", "l1", "l2"}) == "j"
    expert.visit("r2")
    assert expert.target("r2", set(PLACES)) is None        # at the end: stop


def test_subgradient_step_lowers_the_hinge_loss_of_a_disagreement():
    model = Model(EXACT.names)
    F = np.zeros((3, len(model.layout)))
    F[0, 0], F[1, 1], F[2, 2] = 1.0, 1.0, 1.0
    from policy.learning.dagger import Example
    ex = Example(F, expert=0, blocks=[0])
    learner = Learner(model, gamma=0.7, regularization=1e-4)
    assert learner.hinge(ex) == pytest.approx(1.0)
    learner.step(ex)                                   # α_1 = 1: W −= F_a* − F_a'
    assert model.weights[0, 0] == pytest.approx(-1.0)
    assert learner.hinge(ex) == pytest.approx(0.0)


def test_dagger_lowers_training_loss_and_follows_a_held_out_turn_right():
    model = tiny_model()
    policy = Policy(model, similarity=EXACT)
    held_out = SDC(verb="turn right", relation="to", landmark="box")
    box_world = {"box": "right", "lamp": "left", "chair": "ahead"}
    untrained_end = follow(policy, held_out, box_world)
    assert untrained_end != ("r2", True, 0)
    rng = np.random.default_rng(0)

    def collect(model, iteration, follow_expert):
        for verb, arm, lm, objects in TRAIN:
            examples = []
            end, stopped, wrong = follow(policy, SDC(verb=verb, relation="to", landmark=lm), objects,
                                         Expert(ROUTE[arm], lm), follow_expert, examples, rng)
            yield Outcome(examples, wrong, stopped and end == ROUTE[arm][-1])

    result = dagger(collect, model, iterations=6, gamma=0.7, regularization=1e-4, passes=3, seed=0)
    first, last = result.reports[0], result.reports[-1]
    assert last.hinge_after < first.hinge_before
    assert last.disagreement < result.reports[1].disagreement or last.disagreement == 0
    assert follow(policy, held_out, box_world)[:2] == ("r2", True)


def test_a_diverging_policy_yields_recovery_examples_that_lead_back():
    model = tiny_model()
    model.weights[0, model.layout.index("m1:sin_net_turn")] = -1.0    # a policy that likes left turns
    policy = Policy(model, similarity=EXACT)
    examples = []
    follow(policy, SDC(verb="turn right", relation="to", landmark="chair"), {"chair": "right"},
           Expert(ROUTE["right"], "chair"), False, examples, np.random.default_rng(0))
    recoveries = [e for e in examples if e.recovery]
    assert recoveries, "the left-turning policy never left the demonstration"
    for e in recoveries:
        assert e.expert_path[0] in ("l1", "l2") and "j" in e.expert_path and e.expert_path[-1] == "r2"


def test_graded_margins_grow_with_where_an_action_leaves_the_robot():
    from policy.actions import Candidate
    from policy.learning.dagger import action_margins
    candidates = [Candidate("stop", None, (), None), Candidate("stop", None, (), "box"),
                  Candidate("explore", "a", ("s", "a"), "box"), Candidate("explore", "j", ("s", "a", "j"), "box"),
                  Candidate("explore", "f2", ("s", "a", "j", "f1", "f2"), "box"),
                  Candidate("explore", "j", ("s", "a", "j"), None)]
    # the expert goes to j grounding the box; radius 2 m, another landmark costs at least 0.5
    margins = action_margins(candidates, 3, "s", PLACES, radius=2.0, landmark=0.5)
    assert margins.tolist() == pytest.approx([1.0, 1.0, 0.5, 0.0, 1.0, 0.5])
    # a radius of 0 is the thesis' uniform margin (Eq. 6.12)
    assert action_margins(candidates, 3, "s", PLACES, radius=0.0, landmark=1.0).tolist() == [1, 1, 1, 0, 1, 1]


def test_a_graded_margin_is_met_sooner_near_the_expert():
    from policy.learning.dagger import Example
    model = Model(EXACT.names)
    F = np.zeros((2, len(model.layout)))
    F[0, 0], F[1, 1] = 1.0, 1.0
    learner = Learner(model, gamma=0.7, regularization=0.0)
    near = Example(F, expert=0, blocks=[0], margins=np.array([0.0, 0.25]))
    assert learner.hinge(near) == pytest.approx(0.25)
    model.weights[0, 1] = 0.25                          # the neighbour now costs its margin more
    assert learner.hinge(near) == pytest.approx(0.0)
    assert learner.hinge(Example(F, expert=0, blocks=[0])) == pytest.approx(0.75)


def test_the_expert_grounds_the_directions_word_when_the_map_has_no_node_of_the_label():
    from policy.actions import Candidate
    path = ("s", "a")
    offered = [Candidate("explore", "a", path, g) for g in (None, "trash", "door")]
    expert = Expert(["s", "a"], "trash can", phrase="trash")
    assert offered[expert.choose(offered, "s", {"s", "a"})].landmark == "trash"        # the hypothesized node
    observed = offered + [Candidate("explore", "a", path, "trash can")]
    assert observed[expert.choose(observed, "s", {"s", "a"})].landmark == "trash can"  # the object itself
    assert offered[Expert(["s", "a"], None, phrase="trash").choose(offered, "s", {"s", "a"})].landmark is None


def _wide_decision(n=120, stops=(5, 70), costs=None):
    """A decision of `n` candidates whose first feature is the candidate's index (to tell rows apart)."""
    from policy.actions import Candidate
    from policy.decision import Decision
    model = Model(EXACT.names)
    F = np.zeros((n, len(model.layout)))
    F[:, 0] = np.arange(n)
    candidates = [Candidate("stop" if i in stops else "explore", None if i in stops else f"p{i}", (), None)
                  for i in range(n)]
    costs = np.zeros(n) if costs is None else costs
    return model, Decision(candidates, F, [0], costs, int(np.argmin(costs)), None)


def test_an_example_cut_under_equal_costs_is_drawn_at_random_not_the_first_candidates():
    model, decision = _wide_decision()
    ex = make_example(decision, 40, np.random.default_rng(0), 20)
    rows = ex.F[:, 0].astype(int).tolist()
    assert rows[:3] == [40, 5, 70] and ex.fixed == 3 and len(rows) == 20      # expert, then every stop
    assert sum(r < 17 for r in rows[3:]) < 6          # the first candidates were kept only by chance (about 2)
    # with costs that differ, half the room goes to the cheapest
    costs = np.arange(120, 0, -1.0)                    # the last candidates are the cheapest
    _, decision = _wide_decision(costs=costs)
    rows = make_example(decision, 40, np.random.default_rng(0), 20).F[:, 0].astype(int).tolist()
    assert rows[3:11] == list(range(119, 111, -1))     # half the room of 17: the 8 cheapest
    # under the cap every action is kept
    assert len(make_example(decision, 40, np.random.default_rng(0), 500).F) == 120


def test_shrink_keeps_the_fixed_rows_and_the_actions_the_trained_weights_find_competitive():
    from policy.learning.dagger import shrink
    model, decision = _wide_decision()
    margins = np.linspace(0.0, 1.0, 120)
    ex = make_example(decision, 40, np.random.default_rng(0), 500, margins=margins)
    model.weights[0, 0] = -1.0                        # the higher a row's index, the cheaper
    cut = shrink(ex, model, 23, np.random.default_rng(1))
    rows = cut.F[:, 0].astype(int).tolist()
    assert rows[:3] == [40, 5, 70] and len(rows) == 23 and cut.fixed == 3
    assert rows[3:13] == list(range(119, 109, -1))     # half the room: the cheapest by cost − margin
    assert cut.margins.tolist() == pytest.approx(margins[rows].tolist())
    assert shrink(cut, model, 50, np.random.default_rng(1)) is cut


def test_dagger_cuts_each_iterations_states_after_training_on_them_whole():
    from policy.learning.dagger import Example
    model, decision = _wide_decision()
    seen = []

    def collect(model, iteration, follow_expert):
        ex = make_example(decision, 40, np.random.default_rng(iteration), 500)
        seen.append(len(ex.F))
        yield Outcome([ex], 1, False)

    result = dagger(collect, model, iterations=2, passes=1, cap=16)
    assert seen == [120, 120]
    assert [len(e.F) for e in result.examples] == [16, 16]
    # without a cap the aggregate keeps every action
    assert [len(e.F) for e in dagger(collect, model, iterations=2, passes=1).examples] == [120, 120]


def test_fit_counts_the_states_whose_cheapest_action_is_the_experts_alone():
    from policy.learning.dagger import Example
    model = Model(EXACT.names)
    F = np.zeros((3, len(model.layout)))
    F[1, 0] = 1.0
    learner = Learner(model)
    tied = Example(F, expert=0, blocks=[0])            # zero weights: every action costs the same
    assert learner.fit([tied]) == 0.0
    model.weights[0, 0] = 1.0                          # action 1 now costs more; 0 and 2 still tie
    assert learner.fit([tied]) == 0.0
    F2 = F.copy()
    F2[2, 0] = 2.0
    assert learner.fit([tied, Example(F2, expert=0, blocks=[0])]) == 0.5
