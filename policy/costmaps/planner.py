"""The minimum-cost path over a cost map (thesis Eq. 8.2-8.3): 8-connected, scipy's Dijkstra.

A path's cost is the sum over its steps of length × the mean cost of the two cells it joins;
blocked cells have no edges, and a diagonal step may not cut a blocked corner. The graph is
built with array operations over all cells at once. `path_counts` gives φ(ξ) under exactly
this discretisation, so w·path_counts(ξ) is the cost the planner minimised (what Maximum
Margin Planning compares, Eq. 8.4).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

# (row, col) offsets of the 8-connected neighbours, each undirected edge once
STEPS = ((0, 1), (1, 0), (1, 1), (1, -1))


@dataclass
class Edges:
    """The grid's passable steps: flat cell indices u → v and their lengths (cells)."""

    u: np.ndarray
    v: np.ndarray
    length: np.ndarray


def grid_edges(blocked: np.ndarray) -> Edges:
    ny, nx = blocked.shape
    idx = np.arange(ny * nx).reshape(ny, nx)
    us, vs, ls = [], [], []
    for dr, dc in STEPS:
        r0, r1 = max(0, -dr), ny - max(0, dr)
        c0, c1 = max(0, -dc), nx - max(0, dc)
        a = idx[r0:r1, c0:c1]
        b = idx[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
        ok = ~blocked[r0:r1, c0:c1] & ~blocked[r0 + dr:r1 + dr, c0 + dc:c1 + dc]
        if dr and dc:   # no corner cutting: both orthogonal cells free too
            ok &= ~blocked[r0 + dr:r1 + dr, c0:c1] & ~blocked[r0:r1, c0 + dc:c1 + dc]
        us.append(a[ok])
        vs.append(b[ok])
        ls.append(np.full(int(ok.sum()), np.hypot(dr, dc)))
    return Edges(np.concatenate(us), np.concatenate(vs), np.concatenate(ls))


def cost_graph(cost: np.ndarray, edges: Edges, cell: float) -> csr_matrix:
    flat = cost.ravel()
    w = edges.length * cell * 0.5 * (flat[edges.u] + flat[edges.v])
    n = flat.size
    return csr_matrix((np.concatenate([w, w]), (np.concatenate([edges.u, edges.v]),
                                                np.concatenate([edges.v, edges.u]))), shape=(n, n))


@dataclass
class Tree:
    """One Dijkstra from a source cell: cost to every cell and the predecessor of each."""

    dist: np.ndarray
    pred: np.ndarray

    def path_to(self, target: int) -> list[int]:
        """Flat cell indices from the source to `target`; [] when it cannot be reached."""
        if not np.isfinite(self.dist[target]):
            return []
        path = [int(target)]
        while self.pred[path[-1]] >= 0:
            path.append(int(self.pred[path[-1]]))
        return path[::-1]


def trees(cost: np.ndarray, blocked: np.ndarray, cell: float, sources) -> list[Tree]:
    """Dijkstra from each source (flat indices) over the cost map; blocked cells are unreachable."""
    graph = cost_graph(cost, grid_edges(blocked), cell)
    dist, pred = dijkstra(graph, directed=False, indices=list(sources), return_predecessors=True)
    return [Tree(dist[k], pred[k]) for k in range(len(sources))]


def shortest_path(cost: np.ndarray, blocked: np.ndarray, cell: float, start: int, goals) -> list[int]:
    """The cheapest path from `start` to whichever of `goals` (flat indices) is cheapest to reach."""
    tree = trees(cost, blocked, cell, [start])[0]
    goals = np.asarray(list(goals), dtype=int)
    if goals.size == 0:
        return []
    best = goals[int(np.argmin(tree.dist[goals]))]
    return tree.path_to(int(best))


def path_counts(path: list[int], phi: np.ndarray, cell: float) -> np.ndarray:
    """φ(ξ): per feature, the sum over steps of length × the mean of the two cells' values."""
    flat = phi.reshape(-1, phi.shape[-1])
    if len(path) < 2:
        return np.zeros(flat.shape[1])
    p = np.asarray(path)
    nx = phi.shape[1]
    step = np.hypot(np.diff(p // nx), np.diff(p % nx)) * cell
    return (step[:, None] * 0.5 * (flat[p[:-1]] + flat[p[1:]])).sum(axis=0)

