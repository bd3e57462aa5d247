"""Four-pin binary-gripper caging (the vision-based caging paper), analytically.

Gripper model (the paper's assumption 2): pins 1 and 3 on the gripper's x
axis at ``(±a/2, 0)``, pins 2 and 4 on its y axis at ``(0, ±b/2)``, radius
``r``. Neighbouring pins' surfaces are ``g = sqrt(a² + b²)/2 - 2r`` apart,
the same for all four gaps.

Lemma (planar): a convex polygon that passes between two points must, at
some moment, meet their line only inside the segment between them, so its
width in that line's direction, and hence its minimum width ``w``, is at
most the segment's length. So while ``w > g`` the object's top view cannot
leave through any gap: it is caged in the plane. Extended to every
orientation the object can reach while squeezed (roll and pitch under the
palm), ``min w(roll, pitch) > g`` over the reachable set is a sufficient
condition for the 3D cage as long as the palm keeps the object on the table
side of the pins' tips.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry.projection import ProjectionGrid


@dataclass(frozen=True)
class FourPinGripper:
    """Pin radius and the opening of the two pin pairs.

    Attributes
    ----------
    pin_radius : float
    opening_a : float
        Distance between pins 1 and 3 (centres).
    opening_b : float
        Distance between pins 2 and 4 (centres).
    """

    pin_radius: float
    opening_a: float
    opening_b: float

    @property
    def gap(self) -> float:
        """Surface gap between neighbouring pins."""
        return 0.5 * float(np.hypot(self.opening_a, self.opening_b)) - 2.0 * self.pin_radius

    def pins(self) -> np.ndarray:
        """(4, 2) pin centres in the gripper frame, in the order 1, 2, 3, 4."""
        a, b = 0.5 * self.opening_a, 0.5 * self.opening_b
        return np.array([[a, 0.0], [0.0, b], [-a, 0.0], [0.0, -b]])

    def closed_by(self, fraction: float) -> "FourPinGripper":
        """The gripper with both openings scaled by ``1 - fraction`` (binary squeeze, both pairs together)."""
        return FourPinGripper(self.pin_radius, self.opening_a * (1 - fraction), self.opening_b * (1 - fraction))


def caged_opening_max(width: float, pin_radius: float, ratio: float = 1.0) -> float:
    """Largest ``a`` (with ``b = ratio * a``) for which ``g < width``."""
    return 2.0 * (width + 2.0 * pin_radius) / float(np.hypot(1.0, ratio))


def caging_region(grid: ProjectionGrid, gripper: FourPinGripper) -> np.ndarray:
    """(roll, pitch) cells where ``w > g``: the analytic caging region, (r, p) bool."""
    return grid.width > gripper.gap


def polygon_distances(hulls: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Signed distances of points to padded convex polygons (negative inside).

    Parameters
    ----------
    hulls : (m, k, 2) float
        Counter-clockwise hulls (padding repeats the last vertex).
    points : (m, q, 2) or (q, 2) float

    Returns
    -------
    distance : (m, q) float
    """
    hulls = np.asarray(hulls, dtype=np.float64)
    points = np.broadcast_to(points, (hulls.shape[0],) + np.shape(points)[-2:])
    a = hulls[:, :, None, :]  # (m, k, 1, 2)
    edge = (np.roll(hulls, -1, axis=1) - hulls)[:, :, None, :]
    rel = points[:, None, :, :] - a  # (m, k, q, 2)
    length2 = np.maximum((edge**2).sum(-1), 1e-300)
    t = np.clip((rel * edge).sum(-1) / length2, 0.0, 1.0)
    closest = rel - t[..., None] * edge
    distance = np.sqrt((closest**2).sum(-1)).min(axis=1)  # (m, q)
    # left of every ccw edge (zero-length padding edges give 0: no veto)
    cross = edge[..., 0] * rel[..., 1] - edge[..., 1] * rel[..., 0]
    inside = (cross >= 0).all(axis=1)
    return np.where(inside, -distance, distance)


def placement_grid(yaw_deg, offsets) -> np.ndarray:
    """(y * t, 3) gripper poses (x, y, yaw) relative to the object."""
    yaw_deg, offsets = np.asarray(yaw_deg, float), np.asarray(offsets, float).reshape(-1, 2)
    return np.array([(dx, dy, yaw) for yaw in yaw_deg for dx, dy in offsets])


def pins_in_object_frame(gripper: FourPinGripper, poses: np.ndarray) -> np.ndarray:
    """(n, 4, 2) pin centres for gripper poses ``(x, y, yaw_deg)`` in the object's top-view frame."""
    pins = gripper.pins()
    yaw = np.radians(poses[:, 2])
    c, s = np.cos(yaw), np.sin(yaw)
    x = c[:, None] * pins[None, :, 0] - s[:, None] * pins[None, :, 1] + poses[:, None, 0]
    y = s[:, None] * pins[None, :, 0] + c[:, None] * pins[None, :, 1] + poses[:, None, 1]
    return np.stack([x, y], axis=2)


#: Polygons with more edges than this are tested against an outer polygon
#: made of their support lines in this many evenly spaced directions.
SUPPORT_DIRECTIONS = 64


def support_lines(grid: ProjectionGrid) -> tuple[np.ndarray, np.ndarray]:
    """Outward unit normals and offsets of lines that bound each projection.

    A polygon with at most :data:`SUPPORT_DIRECTIONS` edges gets its own edge
    lines (exact). A larger one gets support lines in evenly spaced
    directions: their intersection contains the polygon and is at most
    ``R (1/cos(pi/64) - 1) = 0.12 % R`` larger, so "a pin clears the outer
    polygon" is a conservative stand-in for "clears the polygon".

    Returns
    -------
    normals : (m, K, 2) float
    offsets : (m, K) float
    """
    hulls, counts = grid.hulls, grid.mask.sum(axis=1)
    m, k = hulls.shape[:2]
    K = min(SUPPORT_DIRECTIONS, int(counts.max()))
    theta = np.linspace(0, 2 * np.pi, K, endpoint=False)
    sampled = np.stack([np.cos(theta), np.sin(theta)], axis=1)
    normals = np.tile(sampled, (m, 1, 1))
    small = counts <= K
    if small.any():
        edges = np.roll(hulls[small], -1, axis=1) - hulls[small]
        lengths = np.linalg.norm(edges, axis=2, keepdims=True)
        own = np.concatenate([edges[..., 1:], -edges[..., :1]], axis=2) / np.where(lengths > 0, lengths, 1.0)
        # zero-length padding edges: reuse the first edge's normal (duplicates change no maximum)
        own = np.where(lengths > 0, own, own[:, :1])
        padded = np.concatenate([own, np.repeat(own[:, :1], max(0, K - k), axis=1)], axis=1)[:, :K]
        normals[small] = padded
    offsets = np.einsum("mkd,mvd->mkv", normals, hulls).max(axis=2)
    return normals, offsets


def cage_table(grid: ProjectionGrid, gripper: FourPinGripper, yaw_deg, offsets) -> np.ndarray:
    """Caging test on the full roll x pitch x yaw x offset grid (the paper's 50 x 50 x 20 x 20).

    A cell is a valid analytic cage when every pin clears the projection
    (its centre is farther than ``r`` beyond one of the bounding lines), the
    gripper centre is inside, and ``w > g``. Pin ``j`` at ``R(yaw) p_j + t``
    is beyond line ``(n, o)`` by ``(R(yaw)^T n) . p_j + n . t - o``: the yaw
    and offset terms are computed once and broadcast, so the cost is one
    add-and-max per (cell, line, yaw, offset, pin).

    Parameters
    ----------
    yaw_deg : (Y,) float
        Gripper yaw in the object's top-view frame.
    offsets : (T, 2) float
        Gripper centre in the object's top-view frame.

    Returns
    -------
    caged : (r, p, Y, T) bool
    """
    normals, lines = support_lines(grid)
    yaw = np.radians(np.asarray(yaw_deg, dtype=np.float64))
    offsets = np.asarray(offsets, dtype=np.float64).reshape(-1, 2)
    cells = len(lines)
    half_a, half_b = 0.5 * gripper.opening_a, 0.5 * gripper.opening_b
    caged = np.zeros((cells, len(yaw), len(offsets)), dtype=bool)
    width_ok = (grid.width > gripper.gap).reshape(-1)
    candidates = np.where(width_ok)[0]
    chunk = max(1, int(4e6 // (normals.shape[1] * len(yaw) * len(offsets))))
    c, s = np.cos(yaw), np.sin(yaw)
    for start in range(0, len(candidates), chunk):
        index = candidates[start : start + chunk]
        nx, ny, o = normals[index, :, 0], normals[index, :, 1], lines[index]
        ux = nx[:, :, None] * c + ny[:, :, None] * s  # (m, K, Y): R(yaw)^T n
        uy = -nx[:, :, None] * s + ny[:, :, None] * c
        shift = (nx[:, :, None] * offsets[:, 0] + ny[:, :, None] * offsets[:, 1] - o[:, :, None])[:, :, None, :]
        centre_inside = shift.max(axis=1) < 0  # (m, 1, T)
        clear = np.broadcast_to(centre_inside, (len(index), len(yaw), len(offsets))).copy()
        for term in (half_a * ux, -half_a * ux, half_b * uy, -half_b * uy):
            clear &= (term[:, :, :, None] + shift).max(axis=1) > gripper.pin_radius
        caged[index] = clear
    return caged.reshape(grid.width.shape + (len(yaw), len(offsets)))


@dataclass(frozen=True)
class Placement:
    """A ranked pin placement.

    Attributes
    ----------
    x, y, yaw_deg : float
        Gripper centre and yaw in the object's top-view frame.
    margin : float
        ``min(pin clearance to the polygon - r, w - g)``.
    """

    x: float
    y: float
    yaw_deg: float
    margin: float


def rank_placements(hull: np.ndarray, width: float, gripper: FourPinGripper, poses: np.ndarray) -> list[Placement]:
    """Placements (x, y, yaw) that cage the projection, best margin first (the paper's Table I)."""
    pins = pins_in_object_frame(gripper, poses)
    distance = polygon_distances(hull[None], np.vstack([pins.reshape(-1, 2), poses[:, :2]]))[0]
    pin_clearance = (distance[: pins.size // 2].reshape(len(poses), 4) - gripper.pin_radius).min(axis=1)
    surrounds = distance[pins.size // 2 :] < 0
    margin = np.minimum(pin_clearance, width - gripper.gap)
    good = np.where((pin_clearance > 0) & surrounds & (width > gripper.gap))[0]
    order = good[np.argsort(-margin[good], kind="stable")]
    return [Placement(float(poses[i, 0]), float(poses[i, 1]), float(poses[i, 2]), float(margin[i])) for i in order]


def squeeze_stop(
    hull: np.ndarray, gripper: FourPinGripper, poses: np.ndarray, steps: int = 400
) -> tuple[np.ndarray, np.ndarray]:
    """Opening at which the closing pins first touch the projection (the attractive function).

    Both pin pairs close together (``closed_by``), sampled in ``steps`` steps.

    Returns
    -------
    stop_fraction : (n,) float
        How far the gripper closed when the first pin touched (1: never;
        nan: a pin already overlaps the projection at the open state).
    touching : (n,) int
        Pins within one closing step of the polygon at the stop (4: all
        pins touch, a form-closure candidate).
    """
    fractions = np.linspace(0.0, 1.0, steps + 1)
    stop = np.ones(len(poses))
    touching = np.zeros(len(poses), dtype=int)
    done = np.zeros(len(poses), dtype=bool)
    step_length = 0.5 * max(gripper.opening_a, gripper.opening_b) / steps
    for fraction in fractions:
        pins = pins_in_object_frame(gripper.closed_by(fraction), poses)
        distance = polygon_distances(hull[None], pins.reshape(-1, 2))[0].reshape(len(poses), 4) - gripper.pin_radius
        hit = (distance.min(axis=1) <= 0) & ~done
        stop[hit] = fraction if fraction > 0 else np.nan
        touching[hit] = (distance[hit] <= 2 * step_length).sum(axis=1)
        done |= hit
        if done.all():
            break
    return stop, touching


@dataclass(frozen=True)
class AttractiveRegion:
    """Squeeze-stop over object yaw x offset relative to the gripper.

    Attributes
    ----------
    yaw_deg : (y,) float
    offsets : (t,) float
        Object offset along the gripper's x axis.
    stop : (y, t) float
        Closing fraction at the first pin contact.
    touching : (y, t) int
        Pins in contact at the stop.
    """

    yaw_deg: np.ndarray
    offsets: np.ndarray
    stop: np.ndarray
    touching: np.ndarray

    def descend(self, yaw_index: int, offset_index: int) -> tuple[int, int]:
        """Follow the steepest increase of the closing fraction (the squeeze pulls the object
        towards a deeper stop) from a cell to a local maximum of ``stop``."""
        i, j = yaw_index, offset_index
        while True:
            best = (self.stop[i, j], i, j)
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    ii, jj = (i + di) % len(self.yaw_deg), j + dj  # yaw wraps around
                    if 0 <= jj < len(self.offsets) and self.stop[ii, jj] > best[0] + 1e-12:  # nan never wins
                        best = (self.stop[ii, jj], ii, jj)
            if (best[1], best[2]) == (i, j):
                return i, j
            i, j = best[1], best[2]


def attractive_region(hull, gripper: FourPinGripper, yaw_deg, offsets, steps: int = 200) -> AttractiveRegion:
    """The squeeze-stop (attractive) function on a yaw x offset grid (offsets along the gripper x axis)."""
    yaw_deg, offsets = np.asarray(yaw_deg, float), np.asarray(offsets, float)
    poses = np.array(
        [(-dx * np.cos(np.radians(-y)), -dx * np.sin(np.radians(-y)), -y) for y in yaw_deg for dx in offsets]
    )
    stop, touching = squeeze_stop(hull, gripper, poses, steps)
    shape = (len(yaw_deg), len(offsets))
    return AttractiveRegion(yaw_deg, offsets, stop.reshape(shape), touching.reshape(shape))
