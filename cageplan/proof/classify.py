"""The sound cell test: blocked, free or mixed.

Setting
-------
The moving object is the *certified* shape of the escape query (the object
eroded by the contact tolerance ``δ``, :mod:`cageplan.world`), in its centred
frame; at pose ``(t, R)`` it occupies ``t + R O``. Inner spheres
``B(c_i, ρ_i) ⊂ O`` come from :mod:`cageplan.proof.spheres`. A cell is
``B x Q`` (:mod:`cageplan.proof.cells`): positions ``t'`` in an axis-aligned box
``B`` and orientations ``R'`` within rotation angle ``θ`` of the cell's centre
orientation ``R`` (for an axially symmetric object ``R'`` is the smallest
rotation from the centre's axis to the pose's axis composed with ``R``, which
describes the same object; for a sphere ``θ = 0``).

Motion bound
------------
A rotation by an angle ``φ <= θ <= π`` moves a point at distance ``|c|`` from
its axis through the origin by at most ``2 sin(φ/2) |c| <= 2 sin(θ/2) |c| =: m_i``.
So over the cell the centre of sphere ``i`` stays in ``(B + R c_i) ⊕ ball(m_i)``:
``|t' + R' c_i - (t'' + R c_i)| <= m_i`` for ``t'' = t'``, a point of the box
``P_i = B + R c_i``.

Blocked
-------
If some obstacle ``K`` has ``max_{p in P_i} dist(p, K) + m_i < ρ_i`` then at every
pose of the cell the centre ``p'`` of sphere ``i`` has ``dist(p', K) < ρ_i``
(distance is 1-Lipschitz): the obstacle reaches into the open ball
``B(p', ρ_i)``, which is inside the object. Every pose of the cell makes the
certified shape's solid overlap ``K``'s: no path whose clearance stays positive,
certified escapes included, passes through the cell. (With
``max_{p in P_i} dist <= dist(t + R c_i, K) + h`` this is the issue's test: the
ball at ``t + R c_i`` of radius ``ρ_i - h - θ |c_i|`` meets ``K``; the bound over
the box used here is never looser.) ``max`` comes from
:meth:`~cageplan.proof.obstacles.ObstacleField.bounds`, exact for the
primitive obstacles and an upper bound otherwise.

Free
----
If for every sphere and every obstacle ``min_{p in P_i} dist(p, K) - m_i >= ρ_i``
then no cell inside this one can ever be blocked: the blocked test of a
sub-cell bounds, from above, distances that are at least that minimum. The
cell is final as far as the over-approximation is concerned, and it is called
free. The issue's condition, the object's clearance at the centre pose
exceeding ``h + θ L``, implies it (the inner spheres are inside the object,
so ``dist(t + R c_i, K) >= ρ_i + clearance``); ``tests/test_proof.py`` checks
that implication on cells of the analytic scenes. Only the blocked test
matters for soundness: a cell wrongly called free or mixed merely joins the
over-approximation.

Mixed
-----
Anything else. Two numbers say how far from final a mixed cell is
(:mod:`cageplan.proof.flood` decides): its *depth*
``max_i,K (ρ_i - min_{p in P_i} dist(p, K) + m_i)`` over the pairs that may
still block, which bounds how far any inner sphere reaches into any obstacle
at any pose of the cell (the sphere's centre stays within ``m_i`` of ``P_i``,
and distance is 1-Lipschitz), and its *uncertainty*, the largest half-range
of a pair's distance bound over the cell plus its rotation term. Where to
split (:class:`Classification`): the axis or the rotation split that most
reduces the uncertainty of the pair of largest uncertainty. Measured on the
torus under a fingertip at 0.75 of its threshold (axial stage, 4D): this rule
proved it with 242k cells; weighting the rotation option by 0.7 (rotation
first) exhausted 120 s at 287k cells in the first flood, by 1.4 (translation
first) took 475k cells, and splitting rotation exactly when its term exceeds
the translational spread took 246k.
"""

from __future__ import annotations

import enum
import logging
from dataclasses import dataclass

import numpy as np

from .obstacles import ObstacleField
from .spheres import InnerSpheres

log = logging.getLogger(__name__)

#: Cells classified per batch (memory: cells x spheres x obstacles floats).
CLASSIFY_CHUNK = 4096
#: Relative margin against rounding in the blocked test (of the largest inner sphere's radius).
BLOCKED_MARGIN = 1e-9


class CellStatus(enum.IntEnum):
    """What a cell's poses do."""

    UNKNOWN = 0  #: not classified yet
    BLOCKED = 1  #: every pose collides
    FREE = 2  #: no sub-cell can be blocked
    MIXED = 3  #: neither; subdivided, or counted as free at the minimum size
    EXCLUDED = 4  #: a rotation cell outside the fundamental domain of the object's symmetry


def chords(theta: np.ndarray) -> np.ndarray:
    """``2 sin(θ/2)``: the largest displacement per unit radius under rotations of angle at most ``θ``."""
    return 2.0 * np.sin(0.5 * np.minimum(theta, np.pi))


@dataclass(frozen=True)
class Classification:
    """The test's answer for a batch of cells, with what refinement needs.

    Attributes
    ----------
    status : (n,) int8
        :class:`CellStatus` values.
    masks : (n, k, w) uint64
        Bit ``i`` of word ``i // 64`` for obstacle ``K``: sphere ``i`` and obstacle ``K`` may still block a
        sub-cell (``min dist - m_i < ρ_i``). A sub-cell inherits its parent's masks: a pair that cannot block
        the parent cannot block any part of it.
    axis : (n,) int8
        Where a split helps most: translation axis 0, 1, 2 or :data:`ROTATION_AXIS`, from the pair of largest
        uncertainty (the box's extents weighted by that obstacle's distance gradient, against the rotation term).
    uncertainty : (n,) float
        Largest half-range of a pair's distance bound over the cell, rotation included:
        ``(max - min) / 2 + m_i`` over the pairs that may still block (0 for blocked and free cells).
    depth : (n,) float
        Largest ``ρ_i - min + m_i`` over the pairs that may still block: no inner sphere reaches deeper than this
        into an obstacle at any pose of the cell (0 for blocked and free cells).
    """

    status: np.ndarray
    masks: np.ndarray
    axis: np.ndarray
    uncertainty: np.ndarray
    depth: np.ndarray


#: Split-axis code of a rotation split.
ROTATION_AXIS = 3
#: Preference for splitting the longer axis when splits reduce a pair's uncertainty equally (per unit length).
TIE_BREAK = 1e-6


def _best_split(obstacle, lo: np.ndarray, hi: np.ndarray, move: np.ndarray, spread: np.ndarray) -> np.ndarray:
    """The split that most reduces a pair's uncertainty, on average over the children.

    Each axis's two halves are bounded; a rotation split is taken to halve the rotation term. Ties go to the
    longest axis (a split across which nothing changes must not win by its index).
    """
    options = np.empty((len(lo), 4))
    for a in range(3):
        mid = 0.5 * (lo[:, a] + hi[:, a])
        total = np.zeros(len(lo))
        for part in (0, 1):
            low, high = lo.copy(), hi.copy()
            (high if part == 0 else low)[:, a] = mid
            below, above = obstacle.bounds(low, high)
            total += 0.5 * (above - below) + move
        options[:, a] = 0.5 * total - TIE_BREAK * (hi[:, a] - lo[:, a])
    options[:, ROTATION_AXIS] = spread - 0.5 * move
    return options.argmin(axis=1).astype(np.int8)


@dataclass(frozen=True, eq=False)
class Classifier:
    """The blocked / free / mixed test for batches of cells.

    Attributes
    ----------
    spheres : InnerSpheres
        Inside the certified object, in its centred frame.
    field : ObstacleField
    """

    spheres: InnerSpheres
    field: ObstacleField

    @property
    def reach(self) -> float:
        return self.spheres.reach

    @property
    def words(self) -> int:
        return (len(self.spheres) + 63) // 64

    def full_mask(self) -> np.ndarray:
        """Masks of a root cell: every pair may block, (k, w) uint64."""
        bits = np.zeros((len(self.field), self.words * 64), dtype=bool)
        bits[:, : len(self.spheres)] = True
        return np.packbits(bits, axis=1, bitorder="little").view(np.uint64).reshape(len(self.field), self.words)

    def classify(self, lower, upper, rotations, theta, masks, split_axes: bool = True) -> Classification:
        """Classify cells.

        Parameters
        ----------
        lower, upper : (n, 3) float
            Translation boxes.
        rotations : (n, 3, 3) float
            Centre orientations.
        theta : (n,) float
            Rotation radii (angles).
        masks : (n, k, w) uint64
            The pairs that may still block (the parents' masks).
        split_axes : bool
            Choose each mixed cell's split axis (``False``: :attr:`Classification.axis` is 0, for cells that are
            split already).

        Returns
        -------
        result : Classification
        """
        parts = [
            self._classify(
                lower[i : i + CLASSIFY_CHUNK],
                upper[i : i + CLASSIFY_CHUNK],
                rotations[i : i + CLASSIFY_CHUNK],
                theta[i : i + CLASSIFY_CHUNK],
                masks[i : i + CLASSIFY_CHUNK],
                split_axes,
            )
            for i in range(0, len(lower), CLASSIFY_CHUNK)
        ]
        if not parts:
            return Classification(np.zeros(0, np.int8), masks[:0], np.zeros(0, np.int8), np.zeros(0), np.zeros(0))
        names = ("status", "masks", "axis", "uncertainty", "depth")
        return Classification(*(np.concatenate([getattr(p, name) for p in parts]) for name in names))

    def _classify(self, lower, upper, rotations, theta, masks, split_axes: bool) -> Classification:
        c, rho = self.spheres.centres, self.spheres.radii
        n, m = len(lower), len(rho)
        lever = np.linalg.norm(c, axis=1)
        chord = chords(theta)
        margin = BLOCKED_MARGIN * float(rho.max())
        bits = np.unpackbits(masks.view(np.uint8), axis=2, bitorder="little")[:, :, :m].astype(bool)
        new_bits = np.zeros((n, len(self.field), self.words * 64), dtype=bool)
        blocked = np.zeros(n, dtype=bool)
        worst = np.full(n, -np.inf)
        deepest = np.zeros(n)
        axis = np.zeros(n, dtype=np.int8)
        for k, obstacle in enumerate(self.field.obstacles):
            cell, sphere = np.nonzero(bits[:, k, :])
            if len(cell) == 0:
                continue
            offset = np.einsum("pij,pj->pi", rotations[cell], c[sphere])
            lo, hi = lower[cell] + offset, upper[cell] + offset
            below, above = obstacle.bounds(lo, hi)
            move = chord[cell] * lever[sphere]
            radius = rho[sphere]
            blocked[cell[above + move < radius - margin]] = True
            active = below - move < radius
            new_bits[cell[active], k, sphere[active]] = True
            owners = cell[active]
            if len(owners):  # np.nonzero keeps the cells sorted: reduce each cell's run of pairs
                starts = np.flatnonzero(np.concatenate([[True], owners[1:] != owners[:-1]]))
                reach_in = np.maximum.reduceat((radius - below + move)[active], starts)
                deepest[owners[starts]] = np.maximum(deepest[owners[starts]], reach_in)
            cell, lo, hi, move = cell[active], lo[active], hi[active], move[active]
            spread = 0.5 * (above[active] - below[active]) + move
            if not split_axes:
                np.maximum.at(worst, cell, spread)
                continue
            # the pair of largest uncertainty of each cell, over the obstacles so far, decides the split axis
            order = np.lexsort((-spread, cell))
            first = order[np.concatenate([[True], cell[order][1:] != cell[order][:-1]])] if len(order) else order
            better = spread[first] > worst[cell[first]]
            first = first[better]
            if len(first) == 0:
                continue
            owner = cell[first]
            worst[owner] = spread[first]
            axis[owner] = _best_split(obstacle, lo[first], hi[first], move[first], spread[first])
        free = ~new_bits.any(axis=(1, 2))
        status = np.where(blocked, CellStatus.BLOCKED, np.where(free, CellStatus.FREE, CellStatus.MIXED))
        status = status.astype(np.int8)
        packed = np.packbits(new_bits, axis=2, bitorder="little").view(np.uint64)
        done = free | blocked
        return Classification(status, packed, axis, np.where(done, 0.0, worst), np.where(done, 0.0, deepest))
