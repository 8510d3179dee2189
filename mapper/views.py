"""`WireView`: the mapper's distribution as the wire shows it, built once per update from views
reused across particles and updates (the `langmap.map/1` and `langmap.map.compact/1` shapes,
docs/contracts.md).

A node's view (`MapNode`) is kept in its particle's `Track` and shared by the particles holding
it; a view of bit-identical values in this update or the last is reused even from another Track
(ISAM2 leaves most estimates as they were), so its JSON text is not written again. Views are
read-only: particles share them.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from bridge.schema import gc_paused
from bridge.messages import MapDistribution, MapNode, NodeTexts, Particle as WireParticle

from .particles import Node, Particle

PAYLOAD_FORMS = ("v1", "compact")


def _hypothesis_key(p: Particle, node: Node, sigma: float) -> tuple:
    """What a hypothesized node's marginal depends on within its Track (Particle.marginal, §5.3):
    the offsets along its anchor chain and the observed node or pose the chain ends at."""
    chain: list = ["hypothesized", sigma, node.id, node.kind, node.label]
    for _ in range(len(p.nodes)):
        chain.append(np.asarray(node.offset).tobytes())
        anchor = node.anchor
        if anchor.startswith("X") and anchor not in p.nodes:
            chain.append(anchor)
            return tuple(chain)
        node = p.nodes[anchor]
        if node.key is not None:
            chain.append(node.key)
            return tuple(chain)
    raise ValueError(f"node {chain[2]!r}: its anchors form a cycle")


def _cov2(cov: np.ndarray) -> tuple:
    """The symmetric part, 0.5 (C + Cᵀ), as nested tuples (in Python floats: the same IEEE sums as numpy's)."""
    (a, b), (c, d) = cov.tolist()
    off = 0.5 * (b + c)
    return ((0.5 * (a + a), off), (off, 0.5 * (d + d)))


class WireView:
    """The last distribution built and its payloads, plus the caches that make the next one cheap."""

    def __init__(self, hypothesis_sigma: float, latest: Optional[MapDistribution] = None):
        self.sigma = hypothesis_sigma
        self.latest = latest                   # the distribution of the current update, once built
        self._payloads: dict[str, str] = {}     # JSON of `latest` per form, built on demand
        self._texts = NodeTexts()              # node JSON texts, reused across updates
        self._values_before: dict = {}         # the last update's views by their values (`_view`)
        self._values_now: dict = {}

    def changed(self) -> None:
        """The mapper folded: the next read builds a new distribution (reusing the unchanged views)."""
        self.latest, self._payloads = None, {}

    def distribution(self, mapper) -> MapDistribution:
        """The wire view of `mapper`'s (a `Mapper`'s) distribution, cached until `changed`."""
        if self.latest is None:
            with gc_paused:     # thousands of views, none in a cycle (bridge.schema.gc_paused)
                self.latest = self._build(mapper)
        return self.latest

    def _build(self, mapper) -> MapDistribution:
        self._values_now = {}
        particles = [WireParticle(weight=float(w), nodes=self.nodes(p), edges=list(p.edges))
                     for p, w in zip(mapper.particles, mapper.weights())]
        self._values_before, self._values_now = self._values_now, {}   # this update's views, for the next
        return MapDistribution(seq=mapper.seq, observation_seq=mapper.observation_seq, stamp=mapper.stamp,
                               ess=mapper.ess, robot=mapper.robot(), places=mapper.places.message(),
                               particles=particles, command_id=mapper.command_id,
                               annotation_seq=mapper.annotation_seq)

    def nodes(self, p: Particle) -> list[MapNode]:
        """A particle's nodes for the wire. Views are kept per Track and shared by the particles
        holding it: an observed node's by its key, a hypothesized node's by what its marginal
        depends on (`_hypothesis_key`), so a view is built once per distinct node."""
        out, views, seen, sigma = [], p.track.views, self._values_now, self.sigma
        for node in p.nodes.values():
            cache_key = (node.key, node.id, node.label) if node.key is not None else _hypothesis_key(p, node, sigma)
            entry = views.get(cache_key)
            if entry is None:
                entry = views[cache_key] = self._view(p, node)
            view, values = entry
            seen[values] = view
            out.append(view)
        return out

    def _view(self, p: Particle, node: Node) -> tuple[MapNode, tuple]:
        """A node's view and the values it is made of. A view of the same values in this update or
        the last (another Track: ISAM2 leaves most estimates bit for bit as they were) is reused,
        so particles share it and its JSON text is not written again."""
        mean, cov = p.marginal(node.id, self.sigma)
        mean, cov, extent = np.asarray(mean, dtype=float), np.asarray(cov, dtype=float), p.extent(node.id)
        extent = None if extent is None else np.asarray(extent, dtype=float)
        values = (node.id, node.kind, node.label, node.status, mean.tobytes(), cov.tobytes(),
                  None if extent is None else (extent.shape, extent.tobytes()))
        view = self._values_now.get(values) or self._values_before.get(values)
        if view is None:
            view = MapNode(node.id, node.kind, node.label, node.status, tuple(mean.tolist()), _cov2(cov),
                           None if extent is None else list(map(tuple, extent.tolist())))
        return view, values

    def payload(self, mapper, form: str = "v1") -> str:
        """The distribution's JSON, `v1` (`MapDistribution.to_json`, the stream's; from node texts
        kept across updates) or `compact` (`to_compact_json`), each built once per update."""
        if form not in PAYLOAD_FORMS:
            raise ValueError(f"format: must be one of {', '.join(PAYLOAD_FORMS)}, got {form!r}")
        if form not in self._payloads:
            dist = self.distribution(mapper)
            if form == "compact":
                self._payloads[form] = dist.to_compact_json()
            else:
                self._texts = self._texts.renewed()     # keeps the texts of nodes still in use
                self._payloads[form] = dist.to_json(self._texts)
        return self._payloads[form]
