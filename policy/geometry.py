"""Path geometry for the §3.4 features: shape of a place-graph path and its relation to points.

Pure numpy over one polyline and many landmark points, so the features of every action
in every particle are computed without Python loops over particles.
"""

from __future__ import annotations

import numpy as np


def wrap(angle):
    """Angle(s) to (-π, π]."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def path_shape(points: np.ndarray, start_heading: float) -> dict:
    """Length, total and net heading change relative to the start heading, displacement in the
    start frame (forward, left), and the final heading (the start heading for an empty path)."""
    steps = np.diff(points, axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    moving = lengths > 1e-9
    headings = np.arctan2(steps[moving, 1], steps[moving, 0])
    if headings.size:
        turns = wrap(np.diff(np.concatenate([[start_heading], headings])))
        final = float(headings[-1])
    else:
        turns = np.zeros(0)
        final = float(start_heading)
    d = points[-1] - points[0]
    c, s = np.cos(start_heading), np.sin(start_heading)
    return {
        "length": float(lengths.sum()),
        "total_turn": float(np.abs(turns).sum()),
        "net_turn": float(wrap(final - start_heading)),
        "forward": float(c * d[0] + s * d[1]),
        "left": float(-s * d[0] + c * d[1]),
        "final_heading": final,
    }


def project(points: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each point in q (n×2): arc length along the polyline of its closest point, and the
    distance to it. A single-point polyline projects everything to arc length 0."""
    if len(points) < 2:
        return np.zeros(len(q)), np.hypot(*(q - points[0]).T)
    a, b = points[:-1], points[1:]
    ab = b - a
    seg_len2 = np.maximum((ab ** 2).sum(axis=1), 1e-12)
    rel = q[:, None, :] - a[None, :, :]                                  # n × segments × 2
    t = np.clip((rel * ab[None]).sum(axis=2) / seg_len2[None], 0.0, 1.0)
    closest = a[None] + t[..., None] * ab[None]
    dist = np.hypot(*(q[:, None, :] - closest).transpose(2, 0, 1))
    best = dist.argmin(axis=1)
    rows = np.arange(len(q))
    cum = np.concatenate([[0.0], np.cumsum(np.sqrt(seg_len2))])
    arc = cum[best] + t[rows, best] * np.sqrt(seg_len2[best])
    return arc, dist[rows, best]
