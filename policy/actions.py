"""Action enumeration (thesis §3.3, Eq. 3.11; belief space Eq. 6.1).

An action is the shortest path in the place graph from the robot to a visited or frontier
place, paired with a landmark grounding, or the stop action. A grounding is a label (or
none): in each map particle it denotes that particle's instance of the label nearest the
path's end, so one action carries a distribution of landmarks across particles (Eq. 6.1).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from bridge.messages import MapDistribution, Places


@dataclass(frozen=True)
class Candidate:
    """One action: `path` runs from the robot to `target` (empty for stop)."""

    kind: str                      # explore | backtrack | stop
    target: Optional[str]
    path: tuple[str, ...]
    landmark: Optional[str]        # a label, or None for "no landmark"


class PlaceGraph:
    """The topological layer (Eq. 3.7) with Euclidean edge lengths, for shortest paths."""

    def __init__(self, places: Places):
        self.ids = [n.id for n in places.nodes]
        self.index = {pid: i for i, pid in enumerate(self.ids)}
        self.xy = np.array([[n.x, n.y] for n in places.nodes], dtype=float).reshape(-1, 2)
        self.frontier = np.array([n.frontier for n in places.nodes], dtype=bool)
        rows, cols, lengths = [], [], []
        for a, b in places.edges:
            i, j = self.index[a], self.index[b]
            if i == j:
                continue
            d = max(float(np.hypot(*(self.xy[i] - self.xy[j]))), 1e-6)
            rows += [i, j]
            cols += [j, i]
            lengths += [d, d]
        n = len(self.ids)
        self.matrix = csr_matrix((lengths, (rows, cols)), shape=(n, n))
        self._trees: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def tree(self, source: str) -> tuple[np.ndarray, np.ndarray]:
        """Distances and predecessors of one Dijkstra from `source` (cached)."""
        if source not in self.index:
            raise ValueError(f"place {source!r} is not in the place graph")
        if source not in self._trees:
            dist, pred = dijkstra(self.matrix, directed=False, indices=self.index[source],
                                  return_predecessors=True)
            self._trees[source] = (dist, pred)
        return self._trees[source]

    def path(self, source: str, target: str) -> Optional[list[str]]:
        """Place ids from source to target along the shortest path, None if unreachable."""
        dist, pred = self.tree(source)
        j = self.index[target]
        if not np.isfinite(dist[j]):
            return None
        out = [j]
        while out[-1] != self.index[source]:
            out.append(int(pred[out[-1]]))
        return [self.ids[k] for k in reversed(out)]

    def reachable(self, source: str) -> list[str]:
        dist, _ = self.tree(source)
        return [pid for pid, d in zip(self.ids, dist) if np.isfinite(d)]

    def polyline(self, ids) -> np.ndarray:
        return self.xy[[self.index[p] for p in ids]].reshape(-1, 2)


def landmark_labels(distribution: MapDistribution) -> list[str]:
    """Every label of a node in any particle, sorted: the candidate groundings besides none."""
    return sorted({node.label for particle in distribution.particles for node in particle.nodes})


def enumerate_actions(distribution: MapDistribution, graph: Optional[PlaceGraph] = None) -> list[Candidate]:
    """A_t of Eq. 6.1: (paths to every other reachable place ∪ stop) × (labels ∪ none)."""
    robot = distribution.places.visited
    if robot is None:
        raise ValueError("the distribution has no current place (places.visited is null)")
    graph = graph or PlaceGraph(distribution.places)
    groundings: list[Optional[str]] = [None, *landmark_labels(distribution)]
    out = [Candidate("stop", None, (), g) for g in groundings]
    for target in graph.reachable(robot):
        if target == robot:
            continue
        path = tuple(graph.path(robot, target))
        kind = "explore" if graph.frontier[graph.index[target]] else "backtrack"
        out.extend(Candidate(kind, target, path, g) for g in groundings)
    return out
