"""The place graph shared by all particles: visited and frontier places with edges (thesis §3.2).

The robot reports places in its drifting odometry frame (REP-105 `odom`); the
mapper serves them in `map` by applying the current correction map ← odom (the solved pose
composed with the inverse of the dead-reckoned one).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import gtsam

from bridge.messages import PlaceNode, Places


@dataclass(frozen=True)
class PlaceMemory:
    """Every place the robot has reported, in the map frame: what the mapper serves to the policy."""

    nodes: dict = field(default_factory=dict)       # id → (x, y, frontier), map frame
    edges: tuple = ()                                # (a, b), each pair once
    visited: Optional[str] = None
    ever_visited: frozenset = frozenset()

    def updated(self, places: Optional[Places], map_from_odom: gtsam.Pose2) -> "PlaceMemory":
        if places is None:
            return self
        nodes = dict(self.nodes)
        visited = self.ever_visited | ({places.visited} if places.visited else set())
        for n in places.nodes:
            x, y = map_from_odom.transformFrom([n.x, n.y])
            nodes[n.id] = (float(x), float(y), bool(n.frontier) and n.id not in visited)
        known = set(self.edges)
        edges = list(self.edges)
        for a, b in places.edges:
            if a != b and (a, b) not in known and (b, a) not in known:
                edges.append((a, b))
                known.add((a, b))
        return PlaceMemory(nodes, tuple(edges), places.visited or self.visited, frozenset(visited))

    def message(self) -> Places:
        return Places(visited=self.visited,
                      nodes=[PlaceNode(id=i, x=x, y=y, frontier=f) for i, (x, y, f) in self.nodes.items()],
                      edges=list(self.edges))
