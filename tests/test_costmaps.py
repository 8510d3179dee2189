"""Cost maps of path constraints and modes (thesis Ch. 8): features, planner, MMP, expected cost, wire."""

import json
import math

import numpy as np
import pytest

from bridge.messages import (SDC, CostMap, MapDistribution, MapNode, Particle, PathConstraint, PlaceNode,
                             Places, RobotEstimate)
from bridge.schema import WireError
from policy.costmaps import learning
from policy.costmaps.expert import Demo
from policy.costmaps.features import Grid, Scene, cell_features, feature_names, settings
from policy.costmaps.model import BASE, CostModel, terms_of
from policy.costmaps.goals import beyond_point
from policy.costmaps.plan import STALLS, ClauseState, _stalled, frontier_hypotheses, place_path, plan_action
from policy.costmaps.planner import path_counts, shortest_path, trees

NAMES = feature_names()
COL = {n: i for i, n in enumerate(NAMES)}


def hand_scene(blocked_cells=(), unknown_cells=(), landmarks=None):
    grid = Grid(0.0, 0.0, 1.0, 7, 5)      # cells centred at x 0..6, y 0..4
    blocked = np.zeros((5, 7), dtype=bool)
    for r, c in blocked_cells:
        blocked[r, c] = True
    unknown = np.zeros_like(blocked)
    for r, c in unknown_cells:
        unknown[r, c] = True
    terrain = np.full((5, 7), -1)
    terrain[:, :2] = settings("features")["terrains"].index("grass")
    return Scene(grid, blocked, unknown, terrain, landmarks or {})


def test_feature_values_on_a_hand_built_grid():
    scene = hand_scene(blocked_cells=[(2, 3)], unknown_cells=[(0, 6)], landmarks={"car": [(6.0, 2.0)]})
    phi = cell_features(scene, start=(0.0, 2.0), goal=(6.0, 2.0), landmark=(3.0, 2.0))
    assert phi.shape == (5, 7, len(NAMES))
    assert np.all(phi[..., COL["one"]] == 1.0)
    # one cell from the blocked cell (3, 2): obstacle_near = 1 - 1/1.5
    assert phi[2, 2, COL["obstacle_near"]] == pytest.approx(1 - 1 / settings("features")["obstacle_near"])
    assert phi[0, 0, COL["obstacle_near"]] == 0.0
    # near:car is exp(-d/3) to the car at (6, 2); no hydrant anywhere
    assert phi[2, 0, COL["near:car"]] == pytest.approx(math.exp(-6 / 3))
    assert np.all(phi[..., COL["near:fire hydrant"]] == 0.0)
    # route along +x: y > 2 is left of the landmark at (3, 2), y < 2 its right
    assert phi[4, 3, COL["left_side"]] > 0.85 and phi[4, 3, COL["right_side"]] < 0.15
    assert phi[0, 3, COL["right_side"]] > 0.85
    assert phi[2, 3, COL["left_side"]] == pytest.approx(0.5)
    assert phi[0, 0, COL["terrain:grass"]] == 1.0 and phi[0, 4, COL["terrain:grass"]] == 0.0
    assert phi[0, 6, COL["unknown"]] == 1.0 and phi[..., COL["unknown"]].sum() == 1.0
    # without a grounded landmark its three features vanish
    free = cell_features(scene, (0.0, 2.0), (6.0, 2.0), None)
    assert np.all(free[..., [COL["landmark_near"], COL["left_side"], COL["right_side"]]] == 0.0)


def test_planner_avoids_blocked_cells_and_counts_match_its_cost():
    scene = hand_scene(blocked_cells=[(r, 3) for r in range(4)])   # a wall with a gap at the top row
    cost = np.ones((5, 7))
    start, goal = 2 * 7 + 0, 2 * 7 + 6
    path = shortest_path(cost, scene.blocked, 1.0, start, [goal])
    assert path[0] == start and path[-1] == goal
    assert all(not scene.blocked.ravel()[c] for c in path) and any(c // 7 == 4 for c in path)
    dist = trees(cost, scene.blocked, 1.0, [start])[0].dist[goal]
    assert path_counts(path, cost[..., None], 1.0)[0] == pytest.approx(dist)


def toy_demo():
    """Straight across costs the same as a detour, but the demonstrator kept off the grass."""
    grid = Grid(0.0, 0.0, 1.0, 9, 5)
    blocked = np.zeros((5, 9), dtype=bool)
    terrain = np.full((5, 9), -1)
    terrain[1:4, 2:7] = settings("features")["terrains"].index("grass")
    scene = Scene(grid, blocked, np.zeros_like(blocked), terrain, {})
    path = [2 * 9, 1 * 9 + 1, 0 * 9 + 2, 3, 4, 5, 6, 1 * 9 + 7, 2 * 9 + 8]   # over the top, around the grass
    phi = {BASE: cell_features(scene, (0.0, 2.0), (8.0, 2.0))}
    return Demo("toy", {"id": "toy"}, scene, 2 * 9, np.array([2 * 9 + 8]), path, phi)


def test_an_mmp_step_lowers_the_loss_on_a_toy_demonstration():
    item = learning.prepare(toy_demo(), settings("learning"))
    weights = learning.initial_weights([BASE])
    p = settings("learning")
    before = learning.loss_and_step(weights, item, p, 0.05, rate=0.05)
    after = learning.loss_and_step(weights, item, p, 0.05)
    assert after < before
    assert weights[BASE][COL["terrain:grass"]] > 0.0     # the step priced the grass the demonstrator avoided


def covert_toy():
    """A wall along a square under watch: the quick way runs beside it in view, the demonstrator
    (open_view priced as the town demonstrator prices exposure) goes round into its lee."""
    grid = Grid(0.0, 0.0, 1.0, 40, 30)            # cells centred at x 0..39, y 0..29
    blocked = np.zeros((30, 40), dtype=bool)
    blocked[6, 4:37] = True                       # the wall; the square is north of it, a lane south
    scene = Scene(grid, blocked, np.zeros_like(blocked), np.full(blocked.shape, -1), {})
    start, goal = (1.0, 8.0), (39.0, 8.0)
    phi = cell_features(scene, start, goal)
    source, goals = int(grid.flat(start)), np.array([int(grid.flat(goal))])
    path = shortest_path(1.0 + 30.0 * phi[..., COL["open_view"]], blocked, grid.cell, source, goals)
    return Demo("toy", {"id": "covert"}, scene, source, goals, path, {BASE: phi, "mode:covertly": phi})


def test_mmp_learns_to_follow_a_covert_demonstration_out_of_view():
    demo = covert_toy()
    view = demo.phi[BASE][..., COL["open_view"]].ravel()
    quick = shortest_path(np.ones(view.reshape(demo.scene.blocked.shape).shape), demo.scene.blocked, 1.0,
                          demo.start, demo.goals)
    assert view[demo.path].mean() < 0.5 * view[quick].mean()      # the toy has a covert way at all
    model, history = learning.learn([demo], params=settings("learning"))
    cost = learning.combined_cost(model.weights, demo.phi, settings("planner")["min_cost"])
    learned = shortest_path(cost, demo.scene.blocked, 1.0, demo.start, demo.goals)
    assert view[learned].mean() <= 0.25 * view[quick].mean()      # the learned path keeps to the lee
    assert history.train[-1] < 0.1 * history.train[0]


def two_particle_distribution(weight_east: float) -> MapDistribution:
    """A robot at the origin of a 13 x 9 m lattice of known places; a barrel either east or west."""
    nodes, edges = [], []
    ids = {}
    for i in range(-6, 7):
        for j in range(-4, 5):
            ids[(i, j)] = f"p{i + 6}_{j + 4}"
            nodes.append(PlaceNode(id=ids[(i, j)], x=float(i), y=float(j), frontier=abs(i) == 6 or abs(j) == 4))
    for (i, j), pid in ids.items():
        for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
            if (i + di, j + dj) in ids:
                edges.append((pid, ids[(i + di, j + dj)]))
    cov = ((0.1, 0.0), (0.0, 0.1))
    east = MapNode(id="b1", kind="object", label="traffic barrel", status="hypothesized", mean=(5.0, 0.0), cov=cov)
    west = MapNode(id="b2", kind="object", label="traffic barrel", status="hypothesized", mean=(-5.0, 0.0), cov=cov)
    return MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=2.0, robot=RobotEstimate(0.0, 0.0, 0.0),
                           places=Places(visited=ids[(0, 0)], nodes=nodes, edges=edges),
                           particles=[Particle(weight_east, [east]), Particle(1 - weight_east, [west])])


@pytest.mark.parametrize("weight_east, heading", [(0.8, 1.0), (0.2, -1.0)])
def test_the_expected_cost_planner_heads_for_the_heavier_particle(weight_east, heading):
    model = CostModel(learning.initial_weights([BASE]))
    sdc = SDC(verb="navigate", relation="to", landmark="traffic barrel", mode="quickly")
    state = ClauseState(start=(0.0, 0.0))
    action = plan_action(sdc, 0, "c1", two_particle_distribution(weight_east), state, model)
    assert action.kind == "explore"
    target_x = float(action.target.split("_")[0][1:]) - 6
    assert np.sign(target_x) == heading
    assert state.costmap.goal[0] == pytest.approx(5.0 * heading)
    assert not state.committed    # neither barrel has been seen


def lattice_places(moved=None, visited=(0, 0)) -> Places:
    """Places on a 1 m lattice x -6..6, y -4..4, 8-connected, every one but `visited` a frontier;
    `moved` maps a lattice point to where odometry drift has put its place."""
    moved = moved or {}
    nodes, edges, ids = [], [], {}
    for i in range(-6, 7):
        for j in range(-4, 5):
            ids[(i, j)] = f"p{i + 6}_{j + 4}"
            x, y = moved.get((i, j), (float(i), float(j)))
            nodes.append(PlaceNode(id=ids[(i, j)], x=x, y=y, frontier=(i, j) != visited))
    for (i, j), pid in ids.items():
        for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):
            if (i + di, j + dj) in ids:
                edges.append((pid, ids[(i + di, j + dj)]))
    return Places(visited=ids[visited], nodes=nodes, edges=edges)


def on_distribution(places: Places) -> MapDistribution:
    return MapDistribution(seq=1, observation_seq=0, stamp=0.0, ess=1.0, robot=RobotEstimate(0.0, 0.0, 0.0),
                           places=places, particles=[Particle(1.0, [])])


def test_a_plan_is_followed_over_the_place_graph_where_drift_put_a_far_place_on_it():
    # the place of lattice point (0, 3) was mapped at (0.5, 0.05): the nearest place to the plan's
    # first half metre, though three steps away on the graph
    distribution = on_distribution(lattice_places(moved={(0, 3): (0.5, 0.05)}))
    grid = Grid(-8.0, -6.0, 0.5, 33, 25)
    cells = [int(grid.flat((x, 0.0))) for x in np.arange(0.0, 5.01, 0.5)]
    scene = Scene(grid, np.zeros((25, 33), dtype=bool), np.zeros((25, 33), dtype=bool), np.full((25, 33), -1), {})
    route = place_path(cells, scene, distribution, step_length=4.0)
    xy = {n.id: (n.x, n.y) for n in distribution.places.nodes}
    assert route[0] == distribution.places.visited and len(route) >= 4
    assert xy[route[-1]] == (4.0, 0.0)                 # four metres along the plan
    assert all(abs(xy[pid][1]) <= 1.0 for pid in route)   # and beside it all the way


def test_the_robot_explores_at_the_edge_of_what_it_knows():
    distribution = on_distribution(lattice_places())
    grid = Grid(-8.0, -6.0, 0.5, 33, 25)
    unknown = grid.centres()[..., 0] > 6.5                 # only east of the places is unseen
    scene = Scene(grid, np.zeros_like(unknown), unknown, np.full(unknown.shape, -1), {})
    hyps = frontier_hypotheses(distribution, scene, searched=[], start=(0.0, 0.0))
    assert hyps and all(h.goal[0] >= 4.5 for h in hyps)
    assert sum(h.weight for h in hyps) == pytest.approx(1.0)
    # once the edge is searched, the rest of the frontier is all there is left
    rest = frontier_hypotheses(distribution, scene, searched=[h.goal for h in hyps] + [(6.0, y) for y in range(-4, 5)],
                               start=(0.0, 0.0))
    assert rest and all(h.goal[0] < 6.0 for h in rest)


def test_a_building_seen_from_its_front_is_as_deep_as_buildings_are():
    # the landmark's own cell is blocked, everything past it along the ray unseen
    scene = hand_scene(blocked_cells=[(2, 2)], unknown_cells=[(2, c) for c in range(3, 7)])
    gap = 1.0
    assert beyond_point(scene, (0.0, 2.0), (2.0, 2.0), "behind", gap)[0] == pytest.approx(3.5)
    assert beyond_point(scene, (0.0, 2.0), (2.0, 2.0), "behind", gap, unseen_extent=2.5)[0] == pytest.approx(5.5)
    # seen free ground just past the wall: the building ends there, whatever buildings usually do
    seen = hand_scene(blocked_cells=[(2, 2)], unknown_cells=[(2, c) for c in range(4, 7)])
    assert beyond_point(seen, (0.0, 2.0), (2.0, 2.0), "behind", gap, unseen_extent=2.5)[0] == pytest.approx(3.5)


def test_a_hypothesis_the_robot_comes_no_nearer_to_is_given_up():
    state = ClauseState()
    assert not any(_stalled(state, (5.0, 0.0), d) for d in (6.0, 4.0, 2.5))     # progress every time
    assert [_stalled(state, (5.0, 0.0), 2.4) for _ in range(STALLS)] == [False] * (STALLS - 1) + [True]
    assert not _stalled(state, (-5.0, 0.0), 2.4)                               # another hypothesis: its own count


def test_terms_of_a_clause():
    sdc = SDC(landmark="barrel", mode="covertly",
              constraints=[PathConstraint(relation="left of", landmark="building", side="left"),
                           PathConstraint(relation="near", landmark="car", negated=True)])
    assert terms_of(sdc) == [(BASE, None), ("mode:covertly", None), ("constraint:left of", "building"),
                             ("constraint:not near", "car")]


def costmap_json(**change):
    m = CostMap.of_grid("c1", 0, ["base", "mode:quickly", "constraint:left of"], 1.0, -2.0, 0.5,
                        np.array([[1.0, -1.0, 0.5], [2.0, 0.0, 3.0]]), [(1.0, -2.0), (1.5, -1.5)], (1.5, -1.5))
    data = json.loads(m.to_json())
    data.update(change)
    return json.dumps(data)


def test_costmap_message_round_trips():
    big = CostMap.of_grid("c1", 0, ["base"], 0.0, 0.0, 0.5, np.arange(100 * 90, dtype=float).reshape(90, 100))
    again = CostMap.from_json(big.to_json())
    assert len(again.cost) > 1 and np.array_equal(again.values(), big.values())
    m = CostMap.from_json(costmap_json())
    assert m.values().shape == (2, 3) and m.values()[0, 1] == -1.0
    assert m.path == [(1.0, -2.0), (1.5, -1.5)] and m.goal == (1.5, -1.5) and m.terms[2] == "constraint:left of"


@pytest.mark.parametrize("change, field", [
    ({"nx": 4}, "cost"),
    ({"cost": ["!!!"]}, "cost"),
    ({"cell": 0.0}, "cell"),
    ({"nx": 0}, "nx"),
    ({"terms": ["mode:go fast!"]}, "terms[0]"),
    ({"sdc_index": -1}, "sdc_index"),
    ({"goal": [1e9, 0.0]}, "goal[0]"),
])
def test_costmap_message_refuses_bad_fields(change, field):
    with pytest.raises(WireError) as err:
        CostMap.from_json(costmap_json(**change))
    assert err.value.field == field


@pytest.mark.parametrize("bad", [np.nan, -0.5])
def test_costmap_message_refuses_bad_costs(bad):
    m = CostMap.of_grid("c1", 0, ["base"], 0.0, 0.0, 0.5, np.array([[1.0, bad]]))
    with pytest.raises(WireError) as err:
        CostMap.from_json(m.to_json())
    assert err.value.field == "cost"


def test_open_view_is_seen_from_known_open_ground_and_hidden_behind_walls_and_the_unknown():
    grid = Grid(0.0, 0.0, 1.0, 40, 21)           # cells centred at x 0..39, y 0..20
    blocked = np.zeros((21, 40), dtype=bool)
    blocked[:, 34] = True                         # a wall across the field at x = 34
    unknown = np.zeros_like(blocked)
    scene = Scene(grid, blocked, unknown, np.full(blocked.shape, -1), {})
    view = cell_features(scene, (0.0, 10.0), (30.0, 10.0))[..., COL["open_view"]]
    assert view[10, 10] > 0.5                      # out on the open ground
    assert view[10, 36] == 0.0                     # in the wall's lee (too narrow to hold a watcher)
    assert 0.0 <= view.min() and view.max() <= 1.0
    unknown[:, :12] = True                          # the left half of the field has not been seen
    seen_less = cell_features(Scene(grid, blocked, unknown, scene.terrain, {}), (0.0, 10.0),
                              (30.0, 10.0))[..., COL["open_view"]]
    assert view[10, 5] > 0.5 and seen_less[10, 5] == 0.0   # no one is known to watch from there
