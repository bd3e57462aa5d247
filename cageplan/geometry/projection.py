"""Top-view projections of a rotated convex hull and their minimum width (rotating calipers).

The object lies on the table; ``roll`` (about x) then ``pitch`` (about y)
tilt it, ``R = Ry(pitch) Rx(roll)``, and the top view drops z. The
projection of the convex hull is the 2D convex hull of the projected
vertices; its width is the smallest distance between two parallel
supporting lines, attained with one line flush with a hull edge (the
rotating-calipers theorem), so it is the minimum over hull edges of the
farthest vertex from that edge's line.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .transforms import rpy_to_matrix


def convex_hull_2d(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise hull vertices of (n, 2) points (Andrew's monotone chain), (k, 2)."""
    pts = np.unique(np.asarray(points, dtype=np.float64), axis=0)
    if len(pts) < 3:
        return pts

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2:
                (ox, oy), (ax, ay) = chain[-2], chain[-1]
                if (ax - ox) * (p[1] - oy) - (ay - oy) * (p[0] - ox) > 0:
                    break
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def caliper_widths(hulls: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Minimum widths of many convex polygons by rotating calipers, O(k) per polygon.

    For each edge in turn, the antipodal vertex (the farthest from the
    edge's line) only moves forward around the polygon, so one pass of two
    pointers visits every (edge, antipode) pair. The pass is vectorised over
    the polygons.

    Parameters
    ----------
    hulls : (m, k, 2) float
        Counter-clockwise polygons, padded beyond ``counts``.
    counts : (m,) int
        Vertex counts (>= 3).

    Returns
    -------
    widths : (m,) float
    """
    hulls = np.asarray(hulls, dtype=np.float64)
    m, k = hulls.shape[:2]
    rows = np.arange(m)
    counts = np.asarray(counts)
    antipode = np.ones(m, dtype=np.int64)
    best = np.full(m, np.inf)

    for i in range(k):
        active = i < counts
        if not active.any():
            break
        a = hulls[rows, np.minimum(i, counts - 1)]
        b = hulls[rows, (i + 1) % counts]
        edge = b - a
        length = np.hypot(edge[:, 0], edge[:, 1])
        normal = np.column_stack([edge[:, 1], -edge[:, 0]]) / np.where(length > 0, length, 1.0)[:, None]

        def depth(index):
            p = hulls[rows, index]
            return np.einsum("ij,ij->i", normal, a - p)

        current = depth(antipode)
        for _ in range(k):
            following = (antipode + 1) % counts
            ahead = depth(following)
            advance = active & (ahead > current + 1e-15 * np.maximum(length, 1e-300))
            if not advance.any():
                break
            antipode = np.where(advance, following, antipode)
            current = np.where(advance, ahead, current)
        best = np.where(active & (length > 0), np.minimum(best, current), best)
    return best


def polygon_width(hull: np.ndarray) -> tuple[float, float]:
    """Minimum width of a convex polygon by rotating calipers.

    Parameters
    ----------
    hull : (k, 2) float
        Counter-clockwise convex polygon.

    Returns
    -------
    width : float
    direction_deg : float
        Direction of the width (normal of the flush edge).
    """
    widths, normals = _edge_widths(np.asarray(hull, dtype=np.float64)[None])
    best = int(np.argmin(widths[0]))
    normal = normals[0, best]
    return float(widths[0, best]), float(np.degrees(np.arctan2(normal[1], normal[0])))


def _edge_widths(hulls: np.ndarray):
    """Per-edge caliper widths of padded hulls (m, k, 2).

    Padding repeats a hull's last vertex, so padded edges have zero length
    (they get +inf) and padded vertices change no maximum.
    """
    edges = np.roll(hulls, -1, axis=1) - hulls
    lengths = np.linalg.norm(edges, axis=2)
    safe = np.where(lengths > 0, lengths, 1.0)
    normals = np.stack([edges[..., 1], -edges[..., 0]], axis=2) / safe[..., None]  # outward for ccw
    # farthest vertex behind each edge line: max over vertices of -(n . (p - p_edge))
    offsets = np.einsum("mek,mek->me", normals, hulls)
    depth = offsets[:, :, None] - np.einsum("mek,mvk->mev", normals, hulls)
    widths = depth.max(axis=2)
    scale = np.abs(hulls).max(axis=(1, 2), keepdims=True)[:, :, 0]
    return np.where(lengths > 1e-12 * scale, widths, np.inf), normals


@dataclass(frozen=True)
class ProjectionGrid:
    """Top-view hulls over a roll x pitch grid.

    Attributes
    ----------
    roll_deg, pitch_deg : (r,), (p,) float
    hulls : (r * p, k, 2) float
        Padded counter-clockwise hulls (padding repeats the last vertex).
    mask : (r * p, k) bool
        Real hull vertices.
    width : (r, p) float
        Minimum width of each projection.
    height : (r, p) float
        Vertical extent of the tilted object (for reachability under a palm).
    """

    roll_deg: np.ndarray
    pitch_deg: np.ndarray
    hulls: np.ndarray
    mask: np.ndarray
    width: np.ndarray
    height: np.ndarray


def tilt_matrix(roll_deg: float, pitch_deg: float) -> np.ndarray:
    """``Ry(pitch) Rx(roll)``, (3, 3) float."""
    return rpy_to_matrix([roll_deg, pitch_deg, 0.0])


def projection_grid(vertices, roll_deg, pitch_deg) -> ProjectionGrid:
    """Projections of the convex hull of ``vertices`` over a roll x pitch grid.

    Parameters
    ----------
    vertices : (n, 3) float
        Object vertices in its resting frame (z up, lying on the table).
    roll_deg, pitch_deg : (r,), (p,) float
    """
    from scipy.spatial import ConvexHull

    points = np.asarray(vertices, dtype=np.float64)
    points = points[ConvexHull(points).vertices]
    roll_deg, pitch_deg = np.asarray(roll_deg, float), np.asarray(pitch_deg, float)
    rotations = np.array([tilt_matrix(r, p) for r in roll_deg for p in pitch_deg])
    rotated = np.einsum("cij,vj->cvi", rotations, points)
    height = (rotated[:, :, 2].max(axis=1) - rotated[:, :, 2].min(axis=1)).reshape(len(roll_deg), len(pitch_deg))
    # qhull's 2D hulls list their vertices counter-clockwise
    hulls = [cell[ConvexHull(cell[:, :2]).vertices, :2] for cell in rotated]
    k = max(len(h) for h in hulls)
    padded = np.array([np.vstack([h, np.repeat(h[-1:], k - len(h), axis=0)]) for h in hulls])
    counts = np.array([len(h) for h in hulls])
    mask = np.arange(k)[None, :] < counts[:, None]
    width = caliper_widths(padded, counts).reshape(len(roll_deg), len(pitch_deg))
    return ProjectionGrid(roll_deg, pitch_deg, padded, mask, width, height)
