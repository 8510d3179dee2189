"""Outdoor towns for thesis Chapter 8: buildings, cars and street objects on open ground.

The thesis' robot follows Tactical Behavior Specifications ("stay to the left of the
building; navigate quickly to a traffic barrel that is behind the building", Table 8.1)
through a training town of buildings, cars, traffic barrels, fire hydrants and a gas station.
This generator builds such a town from a seed, laid out so that every command shape of
Table 8.1 has exactly one meaning in it:

- an open concrete apron at x < `start_area` where the robot starts, facing +x;
- the main building ahead (rectangular or L-shaped), a traffic barrel behind it and a fire
  hydrant to its left as seen from the start;
- a car beside the route with a traffic barrel behind it and a second building behind that;
- a second car far off with a fire hydrant next to it, and two gas pumps;
- a plaza: the open concrete square along the town's edge on the far side from the car (the gas
  pumps and the far car stand on it), the open area under watch that "navigate covertly" keeps
  out of sight of (policy/costmaps/expert.py places its observers there). Every route runs
  between the plaza and the car's side of the town, so a quick path is in the plaza's view
  and a covert one can bend away from it, into the lee of the buildings on the car's side;
- cover: smaller buildings off the plaza, streets apart, so that a path out of sight of the
  plaza exists and differs from the quick one; each keeps clear of every meaning above (no
  street object lies behind or beside one, none is nearer a route than the main building, none
  is behind a car);
- terrain tiles (grass, asphalt, concrete) covering the rest of the ground, a fence around it all.

Buildings are walls (closed polylines: they block sight and motion) plus a `building` object
whose footprint sits just inside them; cars are objects with footprints (they block motion,
not sight). The world's `tasks` list the commands with what they mean (goal object or point,
constraint landmarks by object id), for demonstrations and benches.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..config import load_config
from ..geometry import point_in_polygon
from ..world import World, load_world

FOOTPRINT_INSET = 0.15   # m: a building's footprint lies this far inside its walls
PUMP_SPACING = 3.0       # m between the two gas pumps
PLAZA_ID = "plaza"       # the region the open area under watch is
SIDE_BUILDING_GAP = 9.0  # m from the car to the building behind it: its barrel is not near that building
COVER_MEANING_M = 6.0    # m of misfit a street object keeps from fitting "behind"/"beside" a cover building

Box = tuple[float, float, float, float]   # xmin, ymin, xmax, ymax


def generate(seed: int = 0, sensor_range: Optional[float] = None, params: Optional[dict] = None) -> World:
    """A validated town World; the same seed always gives the same town."""
    p = params or load_config()["generators"]["town"]
    sensor_range = float(sensor_range if sensor_range is not None else p["sensor_range"])
    if not 0 < sensor_range <= 100:
        raise ValueError(f"sensing range {sensor_range} m must be in (0, 100]")
    rng = np.random.default_rng(seed)
    for _ in range(int(p["max_tries"])):
        layout = _attempt(rng, p)
        if layout is not None:
            break
    else:
        raise ValueError(f"could not lay out a town with the parameters of configs/sim.yaml after {p['max_tries']} tries")
    length, width = p["size"]
    fence = [[0.0, -width / 2], [length, -width / 2], [length, width / 2], [0.0, width / 2]]
    data = {
        "name": f"town-s{seed}",
        "robot": {"x": _r(p["start_area"] / 2), "y": 0.0, "theta": 0.0},
        "sensor": {"range": sensor_range, "fov_deg": float(p["fov_deg"])},
        "walls": [fence + [fence[0]]] + [poly + [poly[0]] for poly in layout["buildings"]],
        "objects": layout["objects"],
        "regions": _terrain(rng, p, layout["plaza"]),
        "places": {"grid": float(p["spacing"])},
        "tasks": layout["tasks"],
    }
    first = layout["tasks"][2]
    data["command"], data["goal"] = first["text"], {"object": first["goal"]["object"]}
    return load_world(data)


def _r(v: float) -> float:
    return round(float(v), 3)


def _polygon(box: Box, notch: Optional[tuple[int, float, float]]) -> list[list[float]]:
    """A rectangle, or an L: the rectangle with the corner `notch[0]` (0..3, counter-clockwise
    from xmin/ymin) cut out by fractions `notch[1:]` of its sides."""
    x0, y0, x1, y1 = box
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    if notch is None:
        return [[_r(x), _r(y)] for x, y in corners]
    k, fx, fy = notch
    cx, cy = corners[k]
    dx, dy = (x1 - x0) * fx * (1 if cx == x0 else -1), (y1 - y0) * fy * (1 if cy == y0 else -1)
    cut = [(cx, cy + dy), (cx + dx, cy + dy), (cx + dx, cy)]
    if k % 2 == 1:   # keep the polygon counter-clockwise: enter the notch along x first
        cut = cut[::-1]
    pts = []
    for i, c in enumerate(corners):
        pts.extend(cut if i == k else [c])
    return [[_r(x), _r(y)] for x, y in pts]


def _inset(poly: list[list[float]], d: float) -> list[list[float]]:
    """An axis-aligned (rectilinear, counter-clockwise) polygon moved inwards by `d`."""
    n, out = len(poly), []
    for i in range(n):
        prev, here, nxt = np.array(poly[i - 1]), np.array(poly[i]), np.array(poly[(i + 1) % n])
        inward = [np.array([-(b - a)[1], (b - a)[0]]) / np.linalg.norm(b - a) for a, b in ((prev, here), (here, nxt))]
        out.append([_r(v) for v in here + d * (inward[0] + inward[1])])
    return out


def _building(rng, p, centre, size_ranges) -> tuple[list[list[float]], Box]:
    lx, ly = (float(rng.uniform(*r)) for r in size_ranges)
    box = (centre[0] - lx / 2, centre[1] - ly / 2, centre[0] + lx / 2, centre[1] + ly / 2)
    notch = None
    if rng.random() < p["l_shaped"]:
        notch = (int(rng.integers(4)), float(rng.uniform(0.35, 0.5)), float(rng.uniform(0.35, 0.5)))
    return _polygon(box, notch), box


def _box_distance(pt, box: Box) -> float:
    dx = max(box[0] - pt[0], 0.0, pt[0] - box[2])
    dy = max(box[1] - pt[1], 0.0, pt[1] - box[3])
    return math.hypot(dx, dy)


def _boxes_apart(a: Box, b: Box, gap: float) -> bool:
    return a[2] + gap <= b[0] or b[2] + gap <= a[0] or a[3] + gap <= b[1] or b[3] + gap <= a[1]


def _attempt(rng, p) -> Optional[dict]:
    """One try at the layout; None when something overlaps or a meaning is ambiguous."""
    length, width = p["size"]
    start = (p["start_area"] / 2, 0.0)
    gap_lo, gap_hi = p["behind_gap"]
    clear = p["object_clearance"]
    side = 1.0 if rng.random() < 0.5 else -1.0          # which side of the route the car stands on

    main_poly, main = _building(rng, p, (rng.uniform(*p["main_x"]), rng.uniform(-p["main_y"], p["main_y"])),
                                p["main_building"])
    mcx, mcy = (main[0] + main[2]) / 2, (main[1] + main[3]) / 2
    barrel1 = (main[2] + rng.uniform(gap_lo, gap_hi), mcy + rng.uniform(-1.0, 1.0))
    hydrant1 = (mcx + rng.uniform(-1.5, 1.5), main[3] + rng.uniform(gap_lo, gap_hi))

    car_len, car_wid = p["car"]
    car1 = (rng.uniform(9.0, 11.0), side * rng.uniform(*p["car_offset"]))
    ray = np.subtract(car1, start) / math.dist(car1, start)
    barrel2 = tuple(np.add(car1, ray * (car_len / 2 + rng.uniform(gap_lo, gap_hi))))
    side_poly, side_box = None, None
    size = [float(rng.uniform(*r)) for r in p["side_building"]]
    c2 = np.add(car1, ray * (car_len / 2 + SIDE_BUILDING_GAP + max(size) / 2))
    side_poly, side_box = _building(rng, p, tuple(c2), [[s, s] for s in size])
    # "to the right of the building behind the car": right of the start→building line, past its side
    to_b2 = np.subtract(c2, start) / math.dist(c2, start)
    right = np.array([to_b2[1], -to_b2[0]])
    beside_b2 = tuple(np.add(c2, right * (min(size) / 2 + rng.uniform(gap_lo, gap_hi) + 0.5)))

    car2 = (rng.uniform(30.0, 36.0), -side * rng.uniform(4.0, 10.0))
    hydrant2 = (car2[0] + rng.uniform(-1.0, 1.0), car2[1] + rng.choice([-1.0, 1.0]) * (car_wid / 2 + clear + 0.1))
    pump1 = (rng.uniform(8.0, 11.0), -side * rng.uniform(9.0, 13.0))
    pump2 = (pump1[0] + PUMP_SPACING, pump1[1])

    def car_box(c):
        return (c[0] - car_len / 2, c[1] - car_wid / 2, c[0] + car_len / 2, c[1] + car_wid / 2)

    boxes = [main, side_box, car_box(car1), car_box(car2)]
    if not (_boxes_apart(main, side_box, 3.0) and all(_boxes_apart(a, b, 2.0) for i, a in enumerate(boxes)
                                                      for b in boxes[i + 1:])):
        return None
    points = {"barrel1": barrel1, "hydrant1": hydrant1, "barrel2": barrel2, "hydrant2": hydrant2,
              "pump1": pump1, "pump2": pump2, "beside_b2": beside_b2}
    margin = 2.0
    for name, pt in points.items():
        if not (p["start_area"] + 1.0 <= pt[0] <= length - margin and abs(pt[1]) <= width / 2 - margin):
            return None
        if min(_box_distance(pt, b) for b in boxes) < min(clear, gap_lo) - 1e-9:
            return None
    for box in (main, side_box):
        if not (box[0] >= p["start_area"] + 2 and box[2] <= length - 3 and abs(box[1]) <= width / 2 - 3
                and abs(box[3]) <= width / 2 - 3):
            return None
    pts = list(points.values()) + [car1, car2]
    if min(math.dist(a, b) for i, a in enumerate(pts) for b in pts[i + 1:]) < clear:
        return None
    # each meaning unique: the car near a hydrant is car2, the building near a barrel is the main one
    hydrants, barrels = (hydrant1, hydrant2), (barrel1, barrel2)
    if min(_box_distance(h, car_box(car1)) for h in hydrants) < min(_box_distance(h, car_box(car2))
                                                                     for h in hydrants) + 3.0:
        return None
    if min(_box_distance(b, side_box) for b in barrels) < min(_box_distance(b, main) for b in barrels) + 1.5:
        return None

    def rect(c):
        b = car_box(c)
        return [[_r(b[0]), _r(b[1])], [_r(b[2]), _r(b[1])], [_r(b[2]), _r(b[3])], [_r(b[0]), _r(b[3])]]

    def obj(oid, label, pt, footprint=None):
        o = {"id": oid, "label": label, "x": _r(pt[0]), "y": _r(pt[1])}
        if footprint is not None:
            o["footprint"] = footprint
        return o

    objects = [
        obj("building1", "building", _inner_point(main_poly, main), _inset(main_poly, FOOTPRINT_INSET)),
        obj("building2", "building", _inner_point(side_poly, side_box), _inset(side_poly, FOOTPRINT_INSET)),
        obj("car1", "car", car1, rect(car1)), obj("car2", "car", car2, rect(car2)),
        obj("barrel1", "traffic barrel", barrel1), obj("barrel2", "traffic barrel", barrel2),
        obj("hydrant1", "fire hydrant", hydrant1), obj("hydrant2", "fire hydrant", hydrant2),
        obj("pump1", "gas pump", pump1), obj("pump2", "gas pump", pump2),
    ]
    plaza = _plaza(p, -side)
    cover = _cover(rng, p, boxes, points, start, (car1, car2), main, plaza)
    objects += [obj(f"building{3 + i}", "building", _inner_point(poly, box), _inset(poly, FOOTPRINT_INSET))
                for i, (poly, box) in enumerate(cover)]
    return {"buildings": [main_poly, side_poly] + [poly for poly, _ in cover], "objects": objects,
            "plaza": plaza, "tasks": _tasks(beside_b2)}


def _seen_from(start, ground, figure) -> tuple[float, float]:
    """(along, left) of `figure` from `ground`, on the ray from `start` through `ground`."""
    ray = np.subtract(ground, start)
    ray = ray / max(float(np.hypot(*ray)), 1e-9)
    rel = np.subtract(figure, ground)
    return float(rel @ ray), float(ray[0] * rel[1] - ray[1] * rel[0])


def _stands_clear(centre, box: Box, start, points: dict, cars, main: Box, routes) -> bool:
    """Whether a cover building at `centre` leaves every command one meaning: no barrel behind
    it, near it or beside it and no hydrant beside it as seen from the start (the misfits
    policy/costmaps/plan.py grounds by), it is not behind a car, and it is farther from each
    route to a goal than the main building is."""
    off = COVER_MEANING_M
    for name in ("barrel1", "barrel2", "hydrant1", "hydrant2"):
        along, left = _seen_from(start, centre, points[name])
        if abs(along) < off or (name.startswith("barrel") and
                                (abs(left) + 3 * max(0.0, -along) < off or _box_distance(points[name], box) < off)):
            return False
    for car in cars:
        along, left = _seen_from(start, car, centre)
        if abs(left) + 3 * max(0.0, -along) < off:
            return False
    main_centre = ((main[0] + main[2]) / 2, (main[1] + main[3]) / 2)
    return all(_segment_distance(centre, start, goal) >= _segment_distance(main_centre, start, goal) + off
               for goal in routes)


def _segment_distance(pt, a, b) -> float:
    ab, ap = np.subtract(b, a), np.subtract(pt, a)
    t = float(np.clip(ap @ ab / max(float(ab @ ab), 1e-9), 0.0, 1.0))
    return float(np.hypot(*(ap - t * ab)))


def _plaza(p, sign: float) -> Box:
    """The plaza: from `plaza_edge` metres off the route's axis (y = 0) to the fence on the
    `sign` side of it, past the start area to the far fence."""
    length, width = p["size"]
    near, far = sign * p["plaza_edge"], sign * width / 2
    return (p["start_area"], min(near, far), length, max(near, far))


def _cover(rng, p, boxes: list, points: dict, start, cars, main: Box,
           plaza: Box) -> list[tuple[list[list[float]], Box]]:
    """Up to `cover_buildings` rectangles off the plaza, a street from everything else."""
    length, width = p["size"]
    street = p["cover_street"]
    routes = [points["barrel1"], points["hydrant1"]]
    out, placed = [], list(boxes)
    for _ in range(int(p["cover_tries"])):
        if len(out) >= int(p["cover_buildings"]):
            break
        lx, ly = (float(rng.uniform(*r)) for r in p["cover_size"])
        cx = float(rng.uniform(p["start_area"] + 3 + lx / 2, length - 3 - lx / 2))
        cy = float(rng.uniform(-width / 2 + 3 + ly / 2, width / 2 - 3 - ly / 2))
        box = (cx - lx / 2, cy - ly / 2, cx + lx / 2, cy + ly / 2)
        if not all(_boxes_apart(box, b, street) for b in placed) or not _boxes_apart(box, plaza, 0.0):
            continue
        if min(_box_distance(q, box) for q in points.values()) < street or \
                _box_distance(start, box) < p["start_area"]:
            continue
        if not _stands_clear((cx, cy), box, start, points, cars, main, routes):
            continue
        out.append((_polygon(box, None), box))
        placed.append(box)
    return out


def _inner_point(poly, box: Box) -> tuple[float, float]:
    """A point well inside the building (an L's centroid may fall in its notch): the centre of
    the bounding box, or of the larger remaining arm when that centre is cut away."""
    cx, cy = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2
    candidates = [(cx, cy)] + [((box[0] + cx) / 2 + dx, (box[1] + cy) / 2 + dy)
                               for dx in (0, (box[2] - box[0]) / 2) for dy in (0, (box[3] - box[1]) / 2)]
    return next(c for c in candidates if point_in_polygon(c[0], c[1], [tuple(q) for q in poly]))


def _terrain(rng, p, plaza: Box) -> list[dict]:
    """Concrete apron at the start and the concrete plaza, then tiles of grass, asphalt or concrete
    covering the rest (regions are listed innermost first: the plaza wins over the tiles under it)."""
    length, width = p["size"]
    apron = p["start_area"]
    x0, y0, x1, y1 = (_r(v) for v in plaza)
    regions = [{"id": "apron", "label": "concrete", "polygon": [[0.0, -width / 2], [apron, -width / 2],
                                                                 [apron, width / 2], [0.0, width / 2]]},
               {"id": PLAZA_ID, "label": "concrete", "polygon": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}]
    nx, ny = p["terrain_tiles"]
    xs = np.linspace(apron, length, nx + 1)
    ys = np.linspace(-width / 2, width / 2, ny + 1)
    for i in range(nx):
        for j in range(ny):
            label = str(rng.choice(p["terrain"]))
            regions.append({"id": f"tile{i}_{j}", "label": label,
                            "polygon": [[_r(xs[i]), _r(ys[j])], [_r(xs[i + 1]), _r(ys[j])],
                                        [_r(xs[i + 1]), _r(ys[j + 1])], [_r(xs[i]), _r(ys[j + 1])]]})
    return regions


def _tasks(beside_b2) -> list[dict]:
    """Table 8.1's command shapes in this town, each with its meaning (object ids)."""

    def task(shape, text, goal, mode, constraints=(), relation=None, ground=None):
        return {"shape": shape, "text": text, "goal": goal, "mode": mode,
                "goal_relation": relation, "goal_ground": ground,
                "constraints": [{"relation": r, "landmark": lm} for r, lm in constraints]}

    out = []
    for mode in ("quickly", "covertly"):
        out += [
            task("car-near-hydrant", f"navigate {mode} to a car that is near the fire hydrant",
                 {"object": "car2"}, mode, relation="near", ground="hydrant2"),
            task("building-near-barrel", f"navigate {mode} to the building that is near the traffic barrel",
                 {"object": "building1"}, mode, relation="near", ground="barrel1"),
            task("left-building-barrel-behind", f"stay to the left of the building; navigate {mode} to a "
                 "traffic barrel that is to the back of the building", {"object": "barrel1"}, mode,
                 [("left of", "building1")], "behind", "building1"),
            task("right-car-barrel-behind", f"stay to the right of the car; navigate {mode} to a traffic "
                 "barrel that is behind the car", {"object": "barrel2"}, mode,
                 [("right of", "car1")], "behind", "car1"),
            task("left-building-hydrant-left", f"stay to the left of the building; navigate {mode} to a fire "
                 "hydrant that is to the left of the building", {"object": "hydrant1"}, mode,
                 [("left of", "building1")], "left of", "building1"),
            task("right-car-right-of-building", f"stay to the right of the car; navigate {mode} to the right "
                 "of the building that is behind the car", {"x": _r(beside_b2[0]), "y": _r(beside_b2[1]),
                                                              "near": "building2"}, mode,
                 [("right of", "car1")], "behind", "car1"),
        ]
    for i, t in enumerate(out):
        t["id"] = f"t{i}"
    return out
