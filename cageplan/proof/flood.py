"""The over-approximated free space: adaptive cells, flooded lazily from the start.

Cells form a forest (:class:`CellTree`): the roots are the root translation
box times each root rotation facet. A mixed cell is split where it helps
most (:class:`~cageplan.proof.classify.Classification`): its box in half
across one axis (two children, same rotation cell), or its rotation cell into
its grid children (same box). Leaves partition the configuration space
(rotation cells outside the symmetry's fundamental domain are never created;
their orientations are images of ones that are).

When a mixed cell is final
--------------------------
Which cells are split is a matter of cost and tightness only: any mixed cell
may be counted as free, which merely enlarges the over-approximation. A
mixed leaf is *final* when its depth (:attr:`~cageplan.proof.classify.Classification.depth`,
a bound on how far an inner sphere reaches into an obstacle at any pose of
the cell) is at most its target, when its uncertainty is at most the
minimum size, or when it cannot be split. A leaf deeper than its target is
split until its parts are blocked or shallow, so at a target ``T`` the
visited cells hold only poses at which no inner sphere reaches deeper than
``T`` into an obstacle (cells at the minimum size aside). Cells on the free
side of a contact, large but shallow, stay whole, where an uncertainty target
(the spread of the distances over the cell) splits them. Measured on the
torus under a fingertip at 0.75 of its threshold (axial stage): with
uncertainty targets the 3 mm level leaked and the 1.5 mm level ran out of
120 s at 353k cells; with depth targets the 3 mm level proved it with 242k.

The flood (:meth:`CellTree.flood`)
----------------------------------
Batches of pending cells, those farthest from the far region's centre first
(a leak then reaches the far region early), starting from the leaves holding
the start pose. A pending leaf is classified; blocked leaves stop there;
final leaves are *visited*; other mixed leaves are split, and those of their
children that touch a visited leaf (one of the parent's visited neighbours)
or hold the start become pending. A visited leaf makes every leaf it touches
pending. A cell is pending at most once per flood: once taken it is blocked,
visited or split for good. Within a batch the splits come before the visits,
so a visited cell's neighbours include the children of cells split beside it.
The flood ends when a visited cell reaches the far region (not proven) or
when nothing is pending (proven).

Why an empty pool proves the cage: at that point every non-blocked leaf
``X`` whose closure meets a visited leaf ``V``'s closure is visited. When
``V`` was visited, ``X`` lay in a leaf ``A`` (``X`` or an ancestor), which
touched ``V``; so ``A`` became pending then unless it had been pending
before, and every pending cell is taken before the pool empties. ``A`` was
not taken before ``V``'s visit: it would then have been blocked (so ``X =
A`` is blocked: blocked cells are never split), visited (``X = A``), or split
(then no leaf at ``V``'s visit). Taken after it (or split in the same batch,
before it), ``A`` was blocked, visited, or split with ``V`` among its
visited neighbours (or with its children among ``V``'s neighbours), so the
child holding ``X`` touched ``V`` and became pending; by induction on the
depth, ``X`` was visited. Now take any path of valid poses from the start
that reaches the far region, stopped at its first pose there; its poses lie
in the root box, which contains the far sphere. The set of path parameters
whose pose lies in a visited cell is closed (finitely many closed cells) and
contains 0. It is also open: near a limit of parameters outside it the poses
visit some leaf ``X`` infinitely often, so ``X`` contains the limit pose
(closed) and touches the visited cell holding it; ``X`` is not blocked (it
holds valid poses), so ``X`` is visited. Hence the whole path lies in visited
cells and its last pose in one that reaches the far region, which the flood
would have reported. (With an axial reduction, :mod:`cageplan.proof.symmetry`,
read "the orbit of a cell" for "a cell" throughout.)

Adjacency may over-connect, never under-connect: boxes touch when their
integer ranges overlap or meet; rotation cells of one facet when their
integer boxes do (:meth:`~cageplan.proof.cells.RotationGrid.facet_adjacent`:
exact, where no symmetry maps the facet into itself), others when their
covering balls meet modulo the symmetry
(:meth:`~cageplan.proof.cells.RotationGrid.adjacent`), a superset of the
cells that touch; an axial tree also joins cells on the
axis that a turn about it joins (:meth:`CellTree.touching`).

Neighbour lists
---------------
:meth:`CellTree.neighbours` descends the forest from a seed set, keeping the
nodes that pass the test (a node contains its descendants, so a leaf that
truly touches has ancestors that pass). The seeds are the query's own
remembered neighbours (the leaves that passed when it was last asked: cells
only split, so every leaf touching it now descends from one of them); else
the remembered neighbours of its nearest ancestor that has them, with that
ancestor itself (a leaf touching the query touches the ancestor, so it
descends from one of the ancestor's neighbours or from the ancestor); else
the roots. Remembered leaves that are still leaves passed the test already.
"""

from __future__ import annotations

import enum
import logging
import time
from dataclasses import dataclass

import numpy as np

from .cells import ROTATION_UNITS, TRANSLATION_UNITS, RotationGrid, RotationKind, TranslationFrame
from .classify import ROTATION_AXIS, CellStatus, Classifier, chords
from .symmetry import AXIS

log = logging.getLogger(__name__)

#: Initial capacity of the cell arrays (they double when full).
INITIAL_CAPACITY = 1 << 14
#: Smallest batch of cells a flood step processes.
BATCH_MIN = 256
#: Share of the pending cells a flood step processes (those farthest from the far region's centre first).
BATCH_SHARE = 0.05
#: Most remembered neighbour entries (4 bytes each); past it every list is forgotten and the store starts over.
NEIGHBOUR_STORE_LIMIT = 1 << 25

_FIELDS = (
    "box",
    "rid",
    "status",
    "axis",
    "uncertainty",
    "depth",
    "target",
    "masks",
    "child",
    "nchild",
    "parent",
    "visit",
    "queued",
    "via",
    "far",
    "nb_start",
    "nb_count",
    "stale",
)
#: Fields whose empty value is -1 (indices).
_INDEX_FIELDS = ("child", "parent", "via", "nb_start")
_ROTATION_FIELDS = ("facet", "lo", "size", "centre", "theta", "inner", "key", "first", "count")


class RotationTable:
    """The rotation cells in use, each once: facet, integer box, centre, covering radius and children.

    A product cell stores the index of its rotation cell; splitting a rotation cell for several boxes reuses one
    set of children.

    Parameters
    ----------
    grid : RotationGrid
    """

    def __init__(self, grid: RotationGrid):
        self.grid = grid
        d = max(grid.dims, 1)
        capacity = 256
        self.facet = np.zeros(capacity, dtype=np.int64)
        self.lo = np.zeros((capacity, d), dtype=np.int64)
        self.size = np.zeros(capacity, dtype=np.int64)
        self.centre = np.zeros((capacity, {RotationKind.NONE: 1, RotationKind.S2: 3, RotationKind.SO3: 4}[grid.kind]))
        self.theta = np.zeros(capacity)
        self.inner = np.zeros(capacity, dtype=bool)
        self.key = np.zeros((capacity, 4 if grid.kind is RotationKind.SO3 else 1))
        self.first = np.full(capacity, -1, dtype=np.int64)
        self.count = np.zeros(capacity, dtype=np.int64)
        self.n = 0

    def add(self, facet: np.ndarray, lo: np.ndarray, size: np.ndarray) -> np.ndarray:
        k = len(facet)
        capacity = len(self.size)
        if self.n + k > capacity:
            while capacity < self.n + k:
                capacity *= 2
            for name in _ROTATION_FIELDS:
                old = getattr(self, name)
                new = np.full((capacity,) + old.shape[1:], -1 if name == "first" else 0, dtype=old.dtype)
                new[: self.n] = old[: self.n]
                setattr(self, name, new)
        ids = np.arange(self.n, self.n + k)
        d = self.grid.dims
        self.facet[ids], self.lo[ids, :d], self.size[ids] = facet, lo[:, :d], size
        if self.grid.kind is not RotationKind.NONE:
            self.centre[ids], self.theta[ids] = self.grid.centres(facet, lo[:, :d], size)
            self.inner[ids] = self.grid.inner(self.centre[ids], self.theta[ids])
            self.key[ids] = self.grid.axial_keys(self.centre[ids], AXIS)
        self.n += k
        return ids

    def adjacent(self, ra: np.ndarray, rb: np.ndarray) -> np.ndarray:
        """Whether rotation cells meet (a superset): the exact test on one facet where it applies
        (:meth:`~cageplan.proof.cells.RotationGrid.facet_adjacent`), the balls' test elsewhere."""
        grid = self.grid
        inner = np.take(self.inner, ra) & np.take(self.inner, rb)
        lo_a, lo_b = np.take(self.lo, ra, axis=0), np.take(self.lo, rb, axis=0)
        decided, adjacent = grid.facet_adjacent(
            np.take(self.facet, ra),
            lo_a,
            np.take(self.size, ra),
            np.take(self.facet, rb),
            lo_b,
            np.take(self.size, rb),
            inner,
        )
        ball = np.flatnonzero(~decided)
        if len(ball):
            ba, bb = ra[ball], rb[ball]
            # many cells share rotation cells: the balls' test (a maximum over the symmetry group) runs once per
            # pair of a batch (the hex nut's D6 at 0.8: 7.0k cells/s against 6.2k; the torus unchanged)
            pairs, first, back = np.unique(ba * self.n + bb, return_index=True, return_inverse=True)
            if len(pairs) < len(ball):
                ba, bb, inner_ball = ba[first], bb[first], inner[ball][first]
            else:
                back, inner_ball = None, inner[ball]
            found = grid.adjacent(
                np.take(self.centre, ba, axis=0),
                np.take(self.theta, ba),
                np.take(self.centre, bb, axis=0),
                np.take(self.theta, bb),
                inner_ball,
            )
            adjacent[ball] = found if back is None else found[back]
        return adjacent

    def axial_adjacent(self, ra: np.ndarray, rb: np.ndarray) -> np.ndarray:
        """Whether a turn about the symmetry axis makes rotation cells' balls meet
        (:meth:`~cageplan.proof.cells.RotationGrid.axial_adjacent`)."""
        return self.grid.axial_adjacent(
            np.take(self.key, ra, axis=0),
            np.take(self.theta, ra),
            np.take(self.key, rb, axis=0),
            np.take(self.theta, rb),
            AXIS,
        )

    def children(self, rids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """First child and count of each rotation cell (created on first use; possibly none in the domain)."""
        fresh = np.unique(rids[self.first[rids] < 0])
        if len(fresh):
            d = self.grid.dims
            parent, facet, lo, size = self.grid.children(self.facet[fresh], self.lo[fresh, :d], self.size[fresh])
            new = self.add(facet, lo, size)
            counts = np.bincount(parent, minlength=len(fresh))
            offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
            self.first[fresh] = (new[0] if len(new) else 0) + offsets
            self.count[fresh] = counts
        return self.first[rids], self.count[rids]


class PassOutcome(enum.Enum):
    """How one flood ended."""

    PROVEN = "proven"  #: the start's component closed without reaching the far region
    NOT_PROVEN = "not_proven"  #: a visited cell reaches the far region
    BUDGET = "budget"  #: time or cell budget used up
    START_BLOCKED = "start_blocked"  #: the leaf holding the start is blocked


@dataclass(frozen=True)
class PassResult:
    """One flood.

    Attributes
    ----------
    outcome : PassOutcome
    min_slack : float
        The minimum size: mixed cells whose uncertainty is at most this were counted as free, whatever their depth.
    visited : int
        Cells of the start's component.
    mixed_visited : int
        Of them, mixed cells counted as free.
    steps : int
        Batches processed.
    time_s : float
    escapes : tuple of int
        Visited cells that reached the far region (empty unless not proven).
    motion : float
        Largest ``h + 2 sin(θ/2) L`` over the mixed cells counted as free (``h`` the box's half-diagonal, ``θ``
        the rotation cell's radius, ``L`` the tree's lever): how far an object point may move within such a cell.
    """

    outcome: PassOutcome
    min_slack: float
    visited: int
    mixed_visited: int
    steps: int
    time_s: float
    escapes: tuple = ()
    motion: float = 0.0


class CellTree:
    """The forest of cells of one scene, kept across floods (classifications and splits are reused).

    Parameters
    ----------
    frame : TranslationFrame
    grid : RotationGrid
    classifier : Classifier
    start_position : (3,) float
    start_rotation : (3, 3) float
    target : float
        The roots' depth target (their children inherit it).
    axial : bool
        Positions in the half-plane ``x >= c_x, y = c_y`` of the frame's centre ``c``, each cell standing for its
        orbit about the vertical through ``c`` (:mod:`cageplan.proof.symmetry`).
    lever : float
        ``L`` of :attr:`PassResult.motion` (the object radius).
    """

    def __init__(
        self,
        frame: TranslationFrame,
        grid: RotationGrid,
        classifier: Classifier,
        start_position,
        start_rotation,
        target: float = np.inf,
        axial: bool = False,
        lever: float = 0.0,
    ):
        self.frame, self.grid, self.classifier = frame, grid, classifier
        self.axial, self.lever = axial, float(lever)
        #: Integer x of the symmetry axis (the frame's centre): an axial tree's rectangles start there.
        self.axis_units = TRANSLATION_UNITS // 2
        self.start_position = np.asarray(start_position, dtype=np.float64)
        self.start_facet, self.start_coords = grid.representative(np.asarray(start_rotation, dtype=np.float64))
        full = classifier.full_mask()
        self.rotations = RotationTable(grid)
        capacity = INITIAL_CAPACITY
        self.box = np.zeros((capacity, 6), dtype=np.int64)
        self.rid = np.zeros(capacity, dtype=np.int64)
        self.status = np.zeros(capacity, dtype=np.int8)
        self.axis = np.zeros(capacity, dtype=np.int8)
        self.uncertainty = np.zeros(capacity)
        self.depth = np.zeros(capacity)
        self.target = np.zeros(capacity)
        self.masks = np.zeros((capacity,) + full.shape, dtype=np.uint64)
        self.child = np.full(capacity, -1, dtype=np.int64)
        self.nchild = np.zeros(capacity, dtype=np.int8)
        self.parent = np.full(capacity, -1, dtype=np.int64)
        self.visit = np.zeros(capacity, dtype=np.int32)
        self.queued = np.zeros(capacity, dtype=np.int32)
        self.via = np.full(capacity, -1, dtype=np.int64)
        self.far = np.zeros(capacity)
        # remembered neighbours: entries nb_start .. nb_start + nb_count of the store (nb_start -1: none)
        self.nb_start = np.full(capacity, -1, dtype=np.int64)
        self.nb_count = np.zeros(capacity, dtype=np.int64)
        # reseated (:meth:`reseat`): the masks are another scene's, so the parent is classified first
        self.stale = np.zeros(capacity, dtype=bool)
        self.nb_store = np.zeros(INITIAL_CAPACITY, dtype=np.int32)
        self.nb_used = 0
        self.size = 0
        self.passes = 0
        facets = np.asarray(grid.root_facets(), dtype=np.int64)
        n = len(facets)
        rids = self.rotations.add(
            facets, np.zeros((n, max(grid.dims, 1)), dtype=np.int64), np.full(n, ROTATION_UNITS, dtype=np.int64)
        )
        boxes = np.zeros((n, 6), dtype=np.int64)
        boxes[:, 3:] = TRANSLATION_UNITS
        if axial:  # the half-plane x >= c_x, y = c_y of the frame (:mod:`cageplan.proof.symmetry`)
            boxes[:, [0, 1, 4]] = self.axis_units
        self.roots = self._add(boxes, rids, np.broadcast_to(full, (n,) + full.shape), np.full(n, -1, dtype=np.int64))
        self.target[self.roots] = target

    # -- storage ----------------------------------------------------------------------------------------------------
    @property
    def memory_bytes(self) -> int:
        """Bytes of the cell arrays in use."""
        cells = self.size * sum(getattr(self, name)[:1].nbytes for name in _FIELDS)
        rotations = self.rotations.n * sum(getattr(self.rotations, name)[:1].nbytes for name in _ROTATION_FIELDS)
        return cells + rotations + self.nb_used * self.nb_store.itemsize

    def _grow(self, needed: int) -> None:
        capacity = len(self.status)
        if needed <= capacity:
            return
        while capacity < needed:
            capacity *= 2
        for name in _FIELDS:
            old = getattr(self, name)
            new = np.full((capacity,) + old.shape[1:], -1 if name in _INDEX_FIELDS else 0, dtype=old.dtype)
            new[: self.size] = old[: self.size]
            setattr(self, name, new)

    def _add(self, boxes: np.ndarray, rids: np.ndarray, masks: np.ndarray, parents: np.ndarray) -> np.ndarray:
        n = len(boxes)
        self._grow(self.size + n)
        ids = np.arange(self.size, self.size + n)
        self.box[ids], self.rid[ids], self.masks[ids], self.parent[ids] = boxes, rids, masks, parents
        self.status[ids] = CellStatus.UNKNOWN
        self.size += n
        lower, upper = self.boxes(ids)
        centre = self.frame.centre
        self.far[ids] = np.linalg.norm(np.maximum(np.abs(lower - centre), np.abs(upper - centre)), axis=1)
        return ids

    # -- geometry ---------------------------------------------------------------------------------------------------
    def boxes(self, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        box = np.take(self.box, ids, axis=0)
        return self.frame.bounds(box[:, :3], box[:, 3:])

    def _centres(self, ids: np.ndarray) -> np.ndarray:
        return self.rotations.centre[self.rid[ids]]

    def theta(self, ids: np.ndarray) -> np.ndarray:
        return self.rotations.theta[self.rid[ids]]

    def extents(self, ids: np.ndarray) -> np.ndarray:
        box = np.take(self.box, ids, axis=0)
        return box[:, 3:] - box[:, :3]

    def motion(self, ids: np.ndarray) -> np.ndarray:
        """``h + 2 sin(θ/2) L`` of cells: how far a point at distance ``L`` from the centre moves within them."""
        half = 0.5 * np.linalg.norm(self.extents(ids) * self.frame.unit, axis=1)
        return half + chords(self.theta(ids)) * self.lever

    def reseat(self, classifier: Classifier, start_position, start_rotation) -> int:
        """Take the tree over to another scene of the same object: its cells, splits, depth targets and neighbour
        lists stay, every classification is forgotten.

        Sound because nothing kept depends on the obstacles: the leaves still partition the frame's root box
        times the rotation domain (any partition serves the flood's argument), adjacency and neighbour lists are
        geometry of the cells alone, and cells outside the symmetry's domain stay excluded. Every cell is
        classified again against the new obstacles, top-down (:meth:`classify`), so each gets its masks from
        its parent's new classification as a freshly split cell would. The targets only decide how far cells
        are split, which is a matter of cost and tightness.

        Parameters
        ----------
        classifier : Classifier
            The new scene's (the same inner spheres: the masks index them).
        start_position : (3,) float
        start_rotation : (3, 3) float

        Returns
        -------
        kept : int
            Cells taken over.
        """
        if len(classifier.spheres) != len(self.classifier.spheres) or len(classifier.field) != len(
            self.classifier.field
        ):
            raise ValueError(
                f"a reseated tree needs as many spheres and obstacles: got {len(classifier.spheres)} and "
                f"{len(classifier.field)}, expected {len(self.classifier.spheres)} and {len(self.classifier.field)}"
            )
        n = self.size
        self.classifier = classifier
        self.start_position = np.asarray(start_position, dtype=np.float64)
        self.start_facet, self.start_coords = self.grid.representative(np.asarray(start_rotation, dtype=np.float64))
        excluded = self.status[:n] == CellStatus.EXCLUDED
        self.status[:n] = np.where(excluded, CellStatus.EXCLUDED, CellStatus.UNKNOWN)
        self.masks[self.roots] = classifier.full_mask()
        self.stale[:n] = True
        self.stale[self.roots] = False
        self.visit[:n], self.queued[:n], self.via[:n] = 0, 0, -1
        self.axis[:n], self.uncertainty[:n], self.depth[:n] = 0, 0.0, 0.0
        return n

    def classify(self, ids: np.ndarray, split_axes: bool = True) -> None:
        """Classify the cells of ``ids`` that are still unknown (a reseated cell after its parent; ``split_axes``:
        choose split axes, which cells split already do not need)."""
        ids = ids[self.status[ids] == CellStatus.UNKNOWN]
        if len(ids) == 0:
            return
        stale = ids[self.stale[ids]]
        if len(stale):
            self._inherit(stale)
            ids = ids[self.status[ids] == CellStatus.UNKNOWN]
            if len(ids) == 0:
                return
        lower, upper = self.boxes(ids)
        result = self.classifier.classify(
            lower, upper, self.grid.matrices(self._centres(ids)), self.theta(ids), self.masks[ids], split_axes
        )
        self.status[ids], self.masks[ids] = result.status, result.masks
        self.axis[ids], self.uncertainty[ids], self.depth[ids] = result.axis, result.uncertainty, result.depth

    def _inherit(self, ids: np.ndarray) -> None:
        """Masks of reseated cells (never roots) from their parents, classified first: the cells of a blocked
        parent are blocked and those of a free one free (the tests bound distances over the parent's poses, which
        include theirs), as their classification would find."""
        parents = np.unique(self.parent[ids])
        self.classify(parents, split_axes=False)
        self.stale[ids] = False
        above = self.parent[ids]
        self.masks[ids] = self.masks[above]
        inherited = self.status[above]
        for status in (CellStatus.BLOCKED, CellStatus.FREE):
            self.status[ids[inherited == status]] = status

    def reaches(self, ids: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
        """Whether boxes have a point at least ``radius`` from ``centre`` (may reach the far region)."""
        lower, upper = self.boxes(ids)
        far = np.maximum(np.abs(lower - centre), np.abs(upper - centre))
        return np.linalg.norm(far, axis=1) >= radius

    def contains_start(self, ids: np.ndarray) -> np.ndarray:
        d, r, box, table = self.grid.dims, self.rid[ids], self.box[ids], self.rotations
        rotation = self.grid.contains(
            table.facet[r], table.lo[r, :d], table.size[r], self.start_facet, self.start_coords
        )
        return rotation & self.frame.contains(box[:, :3], box[:, 3:], self.start_position)

    # -- refinement -------------------------------------------------------------------------------------------------
    def splittable(self, ids: np.ndarray) -> np.ndarray:
        can = (self.extents(ids) > 1).any(axis=1)
        if self.grid.kind is not RotationKind.NONE:
            can |= self.rotations.size[self.rid[ids]] > 1
        return can

    def settled(self, ids: np.ndarray, min_slack: float) -> np.ndarray:
        """Whether mixed cells are final (see the module docstring): depth at most the target, uncertainty at most
        ``min_slack``, or no split left."""
        shallow = self.depth[ids] <= np.maximum(self.target[ids], min_slack)
        return shallow | (self.uncertainty[ids] <= min_slack) | ~self.splittable(ids)

    def _split_axes(self, ids: np.ndarray) -> np.ndarray:
        """The classification's split axis, or the longest splittable one where that one cannot split."""
        axis = self.axis[ids].astype(np.int64)
        extent = self.extents(ids)
        rotates = self.grid.kind is not RotationKind.NONE
        can_turn = (self.rotations.size[self.rid[ids]] > 1) if rotates else np.zeros(len(ids), dtype=bool)
        stuck = np.where(axis == ROTATION_AXIS, ~can_turn, extent[np.arange(len(ids)), np.minimum(axis, 2)] <= 1)
        longest = extent.argmax(axis=1)
        fallback = np.where(extent[np.arange(len(ids)), longest] > 1, longest, ROTATION_AXIS)
        return np.where(stuck, fallback, axis)

    def split(self, ids: np.ndarray) -> np.ndarray:
        """Split leaves; returns their children (each parent's children are contiguous: ``child .. + nchild``)."""
        axis = self._split_axes(ids)
        kids = []
        for a in range(3):
            moved = ids[axis == a]
            if len(moved) == 0:
                continue
            box = self.box[moved]
            mid = (box[:, a] + box[:, 3 + a]) // 2
            halves = np.repeat(box, 2, axis=0)
            halves[0::2, 3 + a], halves[1::2, a] = mid, mid
            src = np.repeat(moved, 2)
            new = self._add(halves, self.rid[src], self.masks[src], src)
            self.child[moved], self.nchild[moved] = new[0::2], 2
            self.target[new] = self.target[src]
            kids.append(new)
        turned = ids[axis == ROTATION_AXIS]
        if len(turned):
            first, counts = self.rotations.children(self.rid[turned])
            total = int(counts.sum())
            parent = np.repeat(np.arange(len(turned)), counts)
            offsets = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
            src = turned[parent]
            new = self._add(self.box[src], np.repeat(first, counts) + offsets, self.masks[src], src)
            self.target[new] = self.target[src]
            starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
            self.child[turned] = np.where(counts > 0, (new[0] if len(new) else 0) + starts, -1)
            self.nchild[turned] = counts
            # a rotation cell with no child in the domain had no point of it: nothing is lost by dropping it
            self.status[turned[counts == 0]] = CellStatus.EXCLUDED
            kids.append(new)
        return np.concatenate(kids) if kids else np.zeros(0, dtype=np.int64)

    # -- adjacency --------------------------------------------------------------------------------------------------
    def touching(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Pairwise adjacency test (a superset of touching cells; of touching orbits when axial)."""
        # np.take and per-column comparisons: several times faster than fancy row indexing and (n, 3) reductions
        box_a, box_b = np.take(self.box, a, axis=0), np.take(self.box, b, axis=0)
        ok = (a != b) & (np.take(self.status, b) != CellStatus.EXCLUDED)
        for k in range(3):
            ok &= box_a[:, k] <= box_b[:, 3 + k]
            ok &= box_b[:, k] <= box_a[:, 3 + k]
        if self.grid.kind is RotationKind.NONE or not ok.any():
            return ok
        idx = np.flatnonzero(ok)
        ra, rb = np.take(self.rid, a[idx]), np.take(self.rid, b[idx])
        test = ra != rb  # the same rotation cell meets itself
        if test.any():
            idx, ra, rb = idx[test], ra[test], rb[test]
            adjacent = self.rotations.adjacent(ra, rb)
            if self.axial:
                # both rectangles on the axis: their orbits also meet where a turn about it joins the rotation cells
                turn = ~adjacent & (box_a[idx, 0] == self.axis_units) & (box_b[idx, 0] == self.axis_units)
                if turn.any():
                    adjacent[turn] = self.rotations.axial_adjacent(ra[turn], rb[turn])
            ok[idx] = adjacent
        return ok

    def _expand(self, q: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (query, child) for every child of each node ``n``."""
        counts = self.nchild[n].astype(np.int64)
        total = int(counts.sum())
        if total == 0:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
        offsets = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
        return np.repeat(q, counts), np.repeat(self.child[n], counts) + offsets

    def _remembered(self, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (query, remembered neighbour) of the queries that have a list."""
        start, count = self.nb_start[queries], self.nb_count[queries]
        has = start >= 0
        q, start, count = queries[has], start[has], count[has]
        offsets = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
        return np.repeat(q, count), self.nb_store[np.repeat(start, count) + offsets]

    def _remember(self, queries: np.ndarray, q: np.ndarray, n: np.ndarray) -> None:
        """Store each query's neighbours (pairs ``(q, n)``, every query included even with none)."""
        queries = np.unique(queries)
        order = np.argsort(q, kind="stable")
        q, n = q[order], n[order]
        needed = self.nb_used + len(n)
        if needed > len(self.nb_store):
            self._compact()
            needed = self.nb_used + len(n)
            if needed > NEIGHBOUR_STORE_LIMIT:
                # forget every list: neighbours stay correct (found from the roots), only slower
                self.nb_start[: self.size] = -1
                self.nb_used, needed = 0, len(n)
            capacity = len(self.nb_store)
            while capacity < min(2 * needed, NEIGHBOUR_STORE_LIMIT):  # room to grow before the next compaction
                capacity *= 2
            capacity = max(capacity, needed)
            if capacity > len(self.nb_store):
                store = np.zeros(capacity, dtype=self.nb_store.dtype)
                store[: self.nb_used] = self.nb_store[: self.nb_used]
                self.nb_store = store
        self.nb_store[self.nb_used : self.nb_used + len(n)] = n
        first = np.searchsorted(q, queries)
        self.nb_start[queries] = self.nb_used + first
        self.nb_count[queries] = np.searchsorted(q, queries, side="right") - first
        self.nb_used += len(n)

    def _compact(self) -> None:
        """Keep the lists of leaves only (a split cell's list serves its children's first searches, then nothing)."""
        cells = np.flatnonzero(self.nb_start[: self.size] >= 0)
        self.nb_start[cells[self.child[cells] >= 0]] = -1
        cells = cells[self.child[cells] < 0]
        q, n = self._remembered(cells)
        self.nb_start[cells] = -1
        self.nb_store[: len(n)] = n
        first = np.searchsorted(q, cells)
        self.nb_start[cells] = first
        self.nb_count[cells] = np.searchsorted(q, cells, side="right") - first
        self.nb_used = len(n)

    def neighbours(self, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (query, leaf) of leaves adjacent to each query cell (see "Neighbour lists" in the module docstring).

        Parameters
        ----------
        queries : (k,) int
            Distinct leaves (a query's own descendants are not among its neighbours).

        Returns
        -------
        query, leaf : (p,) int
        """
        queries = np.asarray(queries, dtype=np.int64)
        out_q, out_n = [], []
        own_q, own_n = self._remembered(queries)
        if len(own_n):
            # remembered leaves that are still leaves passed the test when remembered, and nothing of them changed
            still = (self.child[own_n] < 0) & (self.status[own_n] != CellStatus.EXCLUDED)
            out_q.append(own_q[still])
            out_n.append(own_n[still])
            seed_q, seed_n = self._expand(own_q[~still], own_n[~still])  # split since: their children
        else:
            seed_q = seed_n = np.zeros(0, dtype=np.int64)
        seeds_q, seeds_n = [seed_q], [seed_n]
        # the others: from the nearest ancestor's list and the ancestor itself, or from the roots
        rest = queries[self.nb_start[queries] < 0]
        ancestor = self.parent[rest]
        while len(rest):
            known = ancestor < 0
            known[~known] = self.nb_start[ancestor[~known]] >= 0
            found = rest[known & (ancestor >= 0)]
            if len(found):
                anc = ancestor[known & (ancestor >= 0)]
                anc_q, anc_n = self._remembered(anc)
                # map the ancestor's pairs back to the queries (each query has one ancestor)
                slot = np.repeat(np.arange(len(found)), self.nb_count[anc])
                seeds_q += [found[slot], found]
                seeds_n += [anc_n, anc]
            orphans = rest[known & (ancestor < 0)]
            if len(orphans):
                seeds_q.append(np.repeat(orphans, len(self.roots)))
                seeds_n.append(np.tile(self.roots, len(orphans)))
            rest, ancestor = rest[~known], ancestor[~known]
            ancestor = self.parent[ancestor]
        q, n = np.concatenate(seeds_q), np.concatenate(seeds_n)
        while len(q):
            ok = self.touching(q, n)
            q, n = q[ok], n[ok]
            leaf = self.child[n] < 0
            out_q.append(q[leaf])
            out_n.append(n[leaf])
            q, n = self._expand(q[~leaf], n[~leaf])
        q, n = np.concatenate(out_q), np.concatenate(out_n)
        self._remember(queries, q, n)
        return q, n

    def start_leaves(self) -> np.ndarray:
        """Leaves containing the start pose."""
        nodes = self.roots[self.contains_start(self.roots)]
        leaves = []
        while len(nodes):
            leaf = self.child[nodes] < 0
            leaves.append(nodes[leaf])
            _, kids = self._expand(nodes[~leaf], nodes[~leaf])
            nodes = kids[self.contains_start(kids)] if len(kids) else kids
        return np.concatenate(leaves) if leaves else np.zeros(0, dtype=np.int64)

    # -- the flood --------------------------------------------------------------------------------------------------
    def _queue(self, cells: np.ndarray, senders: np.ndarray, mark: int) -> np.ndarray:
        """The cells not yet pending in this flood, each once, marked pending; ``via`` records a sender of each."""
        fresh = self.queued[cells] != mark
        cells, senders = cells[fresh], senders[fresh]
        if len(cells) == 0:
            return cells
        # one representative per cell: the last write wins (``via`` of cells not yet pending serves as scratch)
        slot = np.arange(len(cells))
        self.via[cells] = slot
        first = self.via[cells] == slot
        cells, senders = cells[first], senders[first]
        self.via[cells] = senders
        self.queued[cells] = mark
        return cells

    def flood(
        self,
        min_slack: float,
        goal_centre,
        goal_radius: float,
        deadline: float,
        max_cells: int,
        max_escapes: int = 1,
    ) -> PassResult:
        """Flood the start's component, splitting mixed cells that are not final (see the module docstring).

        Parameters
        ----------
        min_slack : float
            Mixed cells whose uncertainty is at most this count as free, whatever their depth.
        goal_centre : (3,) float
        goal_radius : float
            The far region is ``|t - goal_centre| >= goal_radius``.
        deadline : float
            ``time.perf_counter()`` value at which to stop.
        max_cells : int
        max_escapes : int
            The flood goes on past the far region until this many visited cells reach it (each is a leak to
            refine along, :meth:`focus`).

        Returns
        -------
        result : PassResult
        """
        began = time.perf_counter()
        self.passes += 1
        mark = self.passes
        goal_centre = np.asarray(goal_centre, dtype=np.float64)
        self.via[: self.size] = -1
        seeds = self.start_leaves()
        pending = self._queue(seeds, np.full(len(seeds), -1, dtype=np.int64), mark)
        visited = mixed = steps = 0
        motion = 0.0
        escapes: list[int] = []
        stop_at = 0

        def result(outcome: PassOutcome) -> PassResult:
            return PassResult(
                outcome, min_slack, visited, mixed, steps, time.perf_counter() - began, tuple(escapes), motion
            )

        while len(pending):
            if time.perf_counter() > deadline or self.size > max_cells:
                escapes.clear()
                return result(PassOutcome.BUDGET)
            steps += 1
            cells, pending = self._take(pending)
            self.classify(cells)
            status = self.status[cells]
            open_ = (status != CellStatus.BLOCKED) & (status != CellStatus.EXCLUDED)
            cells, status = cells[open_], status[open_]
            split = status == CellStatus.MIXED
            split[split] = ~self.settled(cells[split], min_slack)
            new_cell, new_from = [], []

            # -- split: children holding the start, or touching a visited neighbour of their parent ------------------
            if split.any():
                parents = cells[split]
                pq, pv = self.neighbours(parents)
                seen = self.visit[pv] == mark
                pq, pv = pq[seen], pv[seen]
                kids = self.split(parents)
                holds = kids[self.contains_start(kids)]
                new_cell.append(holds)
                new_from.append(np.full(len(holds), -1, dtype=np.int64))
                sender, kid = self._expand(pv, pq)
                touch = self.touching(kid, sender)
                new_cell.append(kid[touch])
                new_from.append(sender[touch])

            # -- visit the final cells --------------------------------------------------------------------------------
            final = cells[~split]
            if len(final):
                self.visit[final] = mark
                visited += len(final)
                is_mixed = self.status[final] == CellStatus.MIXED
                mixed += int(is_mixed.sum())
                if is_mixed.any():
                    motion = max(motion, float(self.motion(final[is_mixed]).max()))
                reached = self.reaches(final, goal_centre, goal_radius)
                if reached.any():
                    if not escapes:
                        # go on past the first leak for as many cells again, to find others to refine at once
                        stop_at = 2 * visited
                    escapes.extend(final[reached].tolist())
                    final = final[~reached]  # the far region is reached: no need to go on from there
                if escapes and (len(escapes) >= max_escapes or visited >= stop_at):
                    break
                q, leaf = self.neighbours(final)
                keep = (self.visit[leaf] != mark) & (self.status[leaf] != CellStatus.BLOCKED)
                new_cell.append(leaf[keep])
                new_from.append(q[keep])
            if new_cell:
                fresh = self._queue(np.concatenate(new_cell), np.concatenate(new_from), mark)
                pending = np.concatenate([pending, fresh])
        if escapes:
            return result(PassOutcome.NOT_PROVEN)
        return result(PassOutcome.PROVEN if visited else PassOutcome.START_BLOCKED)

    def _take(self, pending: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The next batch (the pending cells farthest from the frame's centre, where the far region is) and the rest.

        Returns
        -------
        batch, rest : (k,) int, (r,) int
        """
        if len(pending) <= BATCH_MIN:
            return pending, pending[:0]
        count = max(BATCH_MIN, int(BATCH_SHARE * len(pending)))
        chosen = np.zeros(len(pending), dtype=bool)
        chosen[np.argpartition(-self.far[pending], count - 1)[:count]] = True
        return pending[chosen], pending[~chosen]

    # -- leaks no refinement closes -----------------------------------------------------------------------------------
    def free_leak(self, seeds: np.ndarray, goal_centre, goal_radius: float, deadline: float) -> bool:
        """Whether free leaves alone connect one of ``seeds`` (free leaves) to the far region.

        Free leaves are never split and their adjacency never changes, so if a
        later flood visits a seed it reaches the far region through them.
        """
        goal_centre = np.asarray(goal_centre, dtype=np.float64)
        seen = np.zeros(self.size, dtype=bool)
        frontier = seeds[(self.status[seeds] == CellStatus.FREE) & (self.child[seeds] < 0)]
        seen[frontier] = True
        while len(frontier):
            if self.reaches(frontier, goal_centre, goal_radius).any():
                return True
            if time.perf_counter() > deadline:
                return False
            _, leaf = self.neighbours(frontier)
            leaf = np.unique(leaf[(self.status[leaf] == CellStatus.FREE) & ~seen[leaf]])
            seen[leaf] = True
            frontier = leaf
        return False

    def centre_poses(self, ids: np.ndarray, rotation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and rotation matrices of cells' centre poses (``rotation`` where orientation does not matter)."""
        lower, upper = self.boxes(ids)
        if self.grid.kind is RotationKind.NONE:
            return 0.5 * (lower + upper), np.broadcast_to(rotation, (len(ids), 3, 3))
        return 0.5 * (lower + upper), self.grid.matrices(self._centres(ids))

    def visited_free(self) -> np.ndarray:
        """Free leaves the last flood visited."""
        ids = np.flatnonzero(self.visit[: self.size] == self.passes)
        return ids[self.status[ids] == CellStatus.FREE]

    def focus(self, cells, min_slack: float, ratio: float = 2.0) -> int:
        """Lower the targets of the refinable mixed cells on leaks and around them; returns how many.

        A leak is the chain of cells the last flood went through from the start to one of ``cells``; its mixed
        cells and the visited mixed cells touching them get the target ``max(min_slack, depth / ratio)``, so the
        next flood splits them (refinement guided by counterexamples).
        """
        chain = np.unique(np.concatenate([np.asarray(self.escape_chain(c), dtype=np.int64) for c in cells]))
        _, ring = self.neighbours(chain)
        around = np.unique(np.concatenate([chain, ring]))
        around = around[(self.visit[around] == self.passes) & (self.child[around] < 0)]
        around = around[self.status[around] == CellStatus.MIXED]
        refine = around[(self.uncertainty[around] > min_slack) & (self.depth[around] > min_slack)]
        refine = refine[self.splittable(refine)]
        self.target[refine] = np.maximum(min_slack, np.minimum(self.target[refine], self.depth[refine] / ratio))
        return len(refine)

    def escape_chain(self, cell: int) -> list[int]:
        """The cells the flood went through from the start to ``cell`` (its witness of a leak)."""
        chain, seen = [int(cell)], {int(cell)}
        while self.via[chain[-1]] >= 0 and self.via[chain[-1]] not in seen:
            chain.append(int(self.via[chain[-1]]))
            seen.add(chain[-1])
        return chain[::-1]
