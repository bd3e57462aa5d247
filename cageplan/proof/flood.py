"""The over-approximated free space: adaptive cells, flooded lazily from the start.

Cells form a forest (:class:`CellTree`): the roots are the root translation
box times each root rotation facet. A mixed cell is split where it helps
most (:class:`~cageplan.proof.classify.Classification`): its box in half
across one axis (two children, same rotation cell), or its rotation cell into
its grid children (same box). Leaves partition the configuration space
(rotation cells outside the symmetry's fundamental domain are never created;
their orientations are images of ones that are).

The flood (:meth:`CellTree.flood`)
----------------------------------
Batches of pending cells, those nearest the far region first, starting from
the leaves containing the start pose. A pending leaf is classified; blocked
leaves stop there; free leaves and mixed leaves whose uncertainty is at most
their target (or the minimum size) are *visited*; other mixed leaves are split and those of
their children that touch a visited cell that sent the parent on (or contain
the start) become pending. A visited leaf makes every leaf it touches
pending. The flood ends when a visited cell reaches the far region (not
proven) or when nothing is pending (proven).

Why an empty pool proves the cage: at that point every non-blocked leaf whose
closure meets a visited leaf's closure is visited. (A leaf touching visited
cell ``V`` descends from the leaf ``A`` that existed when ``V`` was visited;
``A`` touched ``V`` too, so ``V`` sent it on; when ``A`` was taken it was
blocked (then ``A`` is that leaf, and blocked), visited, or split, and its
children touching ``V`` went on in turn, down to the leaf.) Take any path of
valid poses from the start that reaches the far region, stopped at its first
pose there; its poses lie in the root box, which contains the far sphere. The
set of path parameters whose pose lies in a visited cell is closed (finitely
many closed cells) and contains 0. It is also open: near a limit of
parameters outside it the poses visit some leaf ``X`` infinitely often, so
``X`` contains the limit pose (closed) and touches the visited cell holding
it; ``X`` is not blocked (it holds valid poses), so ``X`` is visited. Hence the
whole path lies in visited cells and its last pose in one that reaches the
far region, which the flood would have reported.

Adjacency may over-connect, never under-connect: boxes touch when their
integer ranges overlap or meet, rotation cells when their covering balls
meet modulo the symmetry (:meth:`~cageplan.proof.cells.RotationGrid.adjacent`),
a superset of the cells that touch. Neighbours are found by descending the
forest, keeping nodes that pass the test (a node contains its descendants,
so a leaf that truly touches has ancestors that pass).
"""

from __future__ import annotations

import enum
import logging
import time
from dataclasses import dataclass

import numpy as np

from .cells import ROTATION_UNITS, TRANSLATION_UNITS, RotationGrid, RotationKind, TranslationFrame
from .classify import ROTATION_AXIS, CellStatus, Classifier
from .symmetry import AXIS

log = logging.getLogger(__name__)
import os
DEPTH = os.environ.get("PROOF_DEPTH") == "1"

#: Initial capacity of the cell arrays (they double when full).
INITIAL_CAPACITY = 1 << 14
#: Smallest batch of cells a flood step processes.
BATCH_MIN = 256
#: Share of the pending cells a flood step processes (those nearest the far region first).
BATCH_SHARE = 0.05

_FIELDS = ("box", "rid", "status", "axis", "uncertainty", "depth", "target", "masks", "child", "nchild", "visit", "via")
_ROTATION_FIELDS = ("facet", "lo", "size", "centre", "theta", "inner", "first", "count")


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
        self.n += k
        return ids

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
        Mixed cells whose uncertainty is at most this were counted as free.
    visited : int
        Cells of the start's component.
    mixed_visited : int
        Of them, mixed cells counted as free.
    steps : int
        Batches processed.
    time_s : float
    escapes : tuple of int
        Visited cells that reached the far region (empty unless not proven).
    """

    outcome: PassOutcome
    min_slack: float
    visited: int
    mixed_visited: int
    steps: int
    time_s: float
    escapes: tuple = ()


class CellTree:
    """The forest of cells of one scene, kept across floods (classifications and splits are reused).

    Parameters
    ----------
    frame : TranslationFrame
    grid : RotationGrid
    classifier : Classifier
    start_position : (3,) float
    start_rotation : (3, 3) float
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
    ):
        self.frame, self.grid, self.classifier = frame, grid, classifier
        self.axial = axial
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
        self.visit = np.zeros(capacity, dtype=np.int32)
        self.via = np.full(capacity, -1, dtype=np.int64)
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
        self.roots = self._add(boxes, rids, np.broadcast_to(full, (n,) + full.shape))
        self.target[self.roots] = target

    # -- storage ----------------------------------------------------------------------------------------------------
    @property
    def memory_bytes(self) -> int:
        """Bytes of the cell arrays in use."""
        cells = self.size * sum(getattr(self, name)[:1].nbytes for name in _FIELDS)
        rotations = self.rotations.n * sum(getattr(self.rotations, name)[:1].nbytes for name in _ROTATION_FIELDS)
        return cells + rotations

    def _grow(self, needed: int) -> None:
        capacity = len(self.status)
        if needed <= capacity:
            return
        while capacity < needed:
            capacity *= 2
        for name in _FIELDS:
            old = getattr(self, name)
            fill = -1 if name in ("child", "via") else 0
            new = np.full((capacity,) + old.shape[1:], fill, dtype=old.dtype)
            new[: self.size] = old[: self.size]
            setattr(self, name, new)

    def _add(self, boxes: np.ndarray, rids: np.ndarray, masks: np.ndarray) -> np.ndarray:
        n = len(boxes)
        self._grow(self.size + n)
        ids = np.arange(self.size, self.size + n)
        self.box[ids], self.rid[ids], self.masks[ids] = boxes, rids, masks
        self.status[ids] = CellStatus.UNKNOWN
        self.size += n
        return ids

    # -- geometry ---------------------------------------------------------------------------------------------------
    def boxes(self, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        box = self.box[ids]
        return self.frame.bounds(box[:, :3], box[:, 3:])

    def _centres(self, ids: np.ndarray) -> np.ndarray:
        return self.rotations.centre[self.rid[ids]]

    def theta(self, ids: np.ndarray) -> np.ndarray:
        return self.rotations.theta[self.rid[ids]]

    def extents(self, ids: np.ndarray) -> np.ndarray:
        box = self.box[ids]
        return box[:, 3:] - box[:, :3]

    def classify(self, ids: np.ndarray) -> None:
        """Classify the cells of ``ids`` that are still unknown."""
        ids = ids[self.status[ids] == CellStatus.UNKNOWN]
        if len(ids) == 0:
            return
        lower, upper = self.boxes(ids)
        result = self.classifier.classify(
            lower, upper, self.grid.matrices(self._centres(ids)), self.theta(ids), self.masks[ids]
        )
        self.status[ids], self.masks[ids] = result.status, result.masks
        self.axis[ids], self.uncertainty[ids], self.depth[ids] = result.axis, result.uncertainty, result.depth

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

    def split(self, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Split leaves; returns the children and the index into ``ids`` of each child's parent."""
        axis = self._split_axes(ids)
        kids, parents = [], []
        for a in range(3):
            chosen = np.flatnonzero(axis == a)
            if len(chosen) == 0:
                continue
            moved = ids[chosen]
            box = self.box[moved]
            mid = (box[:, a] + box[:, 3 + a]) // 2
            halves = np.repeat(box, 2, axis=0)
            halves[0::2, 3 + a], halves[1::2, a] = mid, mid
            src = np.repeat(moved, 2)
            new = self._add(halves, self.rid[src], self.masks[src])
            self.child[moved], self.nchild[moved] = new[0::2], 2
            self.target[new] = self.target[src]
            kids.append(new)
            parents.append(np.repeat(chosen, 2))
        chosen = np.flatnonzero(axis == ROTATION_AXIS)
        if len(chosen):
            turned = ids[chosen]
            first, counts = self.rotations.children(self.rid[turned])
            total = int(counts.sum())
            parent = np.repeat(np.arange(len(turned)), counts)
            offsets = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
            src = turned[parent]
            new = self._add(self.box[src], np.repeat(first, counts) + offsets, self.masks[src])
            self.target[new] = self.target[src]
            starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
            self.child[turned] = np.where(counts > 0, (new[0] if len(new) else 0) + starts, -1)
            self.nchild[turned] = counts
            # a rotation cell with no child in the domain had no point of it: nothing is lost by dropping it
            self.status[turned[counts == 0]] = CellStatus.EXCLUDED
            kids.append(new)
            parents.append(chosen[parent])
        if not kids:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
        return np.concatenate(kids), np.concatenate(parents)

    # -- adjacency --------------------------------------------------------------------------------------------------
    def touching(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Pairwise adjacency test (a superset of touching cells; of touching orbits when axial)."""
        box_a, box_b = self.box[a], self.box[b]
        ok = ((box_a[:, :3] <= box_b[:, 3:]) & (box_b[:, :3] <= box_a[:, 3:])).all(axis=1)
        ok &= a != b
        ok &= self.status[b] != CellStatus.EXCLUDED
        if self.grid.kind is RotationKind.NONE or not ok.any():
            return ok
        idx = np.flatnonzero(ok)
        ra, rb = self.rid[a[idx]], self.rid[b[idx]]
        test = ra != rb
        if test.any():
            ra, rb, table = ra[test], rb[test], self.rotations
            adjacent = self.grid.adjacent(
                table.centre[ra], table.theta[ra], table.centre[rb], table.theta[rb], table.inner[ra] & table.inner[rb]
            )
            if self.axial:
                # both rectangles on the axis: their orbits also meet where a turn about it joins the rotation cells
                on_axis = (box_a[idx[test], 0] == self.axis_units) & (box_b[idx[test], 0] == self.axis_units)
                turn = on_axis & ~adjacent
                if turn.any():
                    adjacent[turn] = self.grid.axial_adjacent(
                        table.centre[ra[turn]], table.theta[ra[turn]], table.centre[rb[turn]], table.theta[rb[turn]],
                        AXIS,
                    )
            ok[idx[test]] = adjacent
        return ok

    def _expand(self, q: np.ndarray, n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        counts = self.nchild[n].astype(np.int64)
        total = int(counts.sum())
        if total == 0:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
        offsets = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
        return np.repeat(q, counts), np.repeat(self.child[n], counts) + offsets

    def neighbours(self, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (query, leaf) of leaves adjacent to each query cell."""
        q = np.repeat(queries, len(self.roots))
        n = np.tile(self.roots, len(queries))
        out_q, out_n = [], []
        while len(q):
            ok = self.touching(q, n)
            q, n = q[ok], n[ok]
            leaf = self.child[n] < 0
            out_q.append(q[leaf])
            out_n.append(n[leaf])
            q, n = self._expand(q[~leaf], n[~leaf])
        if not out_q:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
        return np.concatenate(out_q), np.concatenate(out_n)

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
    def flood(
        self,
        min_slack: float,
        goal_centre,
        goal_radius: float,
        deadline: float,
        max_cells: int,
        max_escapes: int = 1,
    ) -> PassResult:
        """Flood the start's component, splitting mixed cells down to ``min_slack`` (see the module docstring).

        Parameters
        ----------
        min_slack : float
            Mixed cells whose uncertainty is at most this, or at most their own target
            (:meth:`focus`), count as free.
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
        # the pool of (cell, sender) pairs still to process; sender -1 marks a leaf holding the start
        seeds = self.start_leaves()
        pool_cell, pool_from = seeds, np.full(len(seeds), -1, dtype=np.int64)
        visited = mixed = steps = 0
        escapes: list[int] = []
        stop_at = 0
        while len(pool_cell):
            if time.perf_counter() > deadline or self.size > max_cells:
                return PassResult(PassOutcome.BUDGET, min_slack, visited, mixed, steps, time.perf_counter() - began)
            steps += 1
            cells, pool_cell, pool_from, pair_cell, pair_from, seed = self._take(pool_cell, pool_from, goal_centre)
            live = (self.visit[cells] != mark) & (self.child[cells] < 0)
            cells, seed = cells[live], seed[live]
            self.classify(cells)
            status = self.status[cells]
            open_ = (status != CellStatus.BLOCKED) & (status != CellStatus.EXCLUDED)
            cells, seed, status = cells[open_], seed[open_], status[open_]
            limit = np.maximum(self.target[cells], min_slack)
            if DEPTH:
                unsettled = (self.depth[cells] > self.target[cells]) & (self.uncertainty[cells] > min_slack)
            else:
                unsettled = self.uncertainty[cells] > limit
            split = (status == CellStatus.MIXED) & unsettled & self.splittable(cells)
            new_cell, new_from = [pool_cell], [pool_from]

            # -- split mixed cells: children touching a cell that sent the parent on, or holding the start ----------
            if split.any():
                parents = cells[split]
                kids, parent_index = self.split(parents)
                seeded = seed[split][parent_index]
                start_kids = kids[seeded & self.contains_start(kids)] if seeded.any() else kids[:0]
                new_cell.append(start_kids)
                new_from.append(np.full(len(start_kids), -1, dtype=np.int64))
                # the (cell, sender) pairs of the split parents, expanded to (child, sender);
                # parents are sorted (cells come from np.unique), so a pair's parent is a binary search away
                where = np.minimum(np.searchsorted(parents, pair_cell), len(parents) - 1)
                relevant = parents[where] == pair_cell if len(pair_cell) else np.zeros(0, dtype=bool)
                if relevant.any():
                    slot, p_from = where[relevant], pair_from[relevant]
                    order = np.argsort(parent_index, kind="stable")
                    counts = np.bincount(parent_index, minlength=len(parents))
                    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
                    k = counts[slot]
                    offsets = np.arange(int(k.sum())) - np.repeat(np.cumsum(k) - k, k)
                    kid = kids[order[np.repeat(starts[slot], k) + offsets]]
                    sender = np.repeat(p_from, k)
                    touch = self.touching(kid, sender)
                    kid, sender = kid[touch], sender[touch]
                    self.via[kid] = sender
                    new_cell.append(kid)
                    new_from.append(sender)

            # -- visit the final cells --------------------------------------------------------------------------------
            final = cells[~split]
            if len(final):
                self.visit[final] = mark
                visited += len(final)
                mixed += int((self.status[final] == CellStatus.MIXED).sum())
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
                q, leaf = q[keep], leaf[keep]
                fresh = self.via[leaf] < 0
                self.via[leaf[fresh]] = q[fresh]
                new_cell.append(leaf)
                new_from.append(q)
            pool_cell, pool_from = np.concatenate(new_cell), np.concatenate(new_from)
        if escapes:
            return PassResult(
                PassOutcome.NOT_PROVEN, min_slack, visited, mixed, steps, time.perf_counter() - began, tuple(escapes)
            )
        outcome = PassOutcome.PROVEN if visited else PassOutcome.START_BLOCKED
        return PassResult(outcome, min_slack, visited, mixed, steps, time.perf_counter() - began)

    def _take(self, pool_cell: np.ndarray, pool_from: np.ndarray, goal_centre: np.ndarray) -> tuple:
        """The next batch: the pending cells nearest the far region (a leak then reaches it early), with their pairs.

        Returns
        -------
        cells : (k,) int
            Sorted, unique.
        rest_cell, rest_from : (r,) int
            The pool without the batch's pairs.
        pair_cell, pair_from : (p,) int
            The batch's (cell, sender) pairs with a sender.
        seed : (k,) bool
            Whether a batch cell holds the start (a pair with sender -1).
        """
        unique, inverse = np.unique(pool_cell, return_inverse=True)
        if len(unique) > BATCH_MIN:
            lower, upper = self.boxes(unique)
            reach = np.linalg.norm(np.maximum(np.abs(lower - goal_centre), np.abs(upper - goal_centre)), axis=1)
            count = max(BATCH_MIN, int(BATCH_SHARE * len(unique)))
            chosen = np.zeros(len(unique), dtype=bool)
            chosen[np.argpartition(-reach, count - 1)[:count]] = True
        else:
            chosen = np.ones(len(unique), dtype=bool)
        in_batch = chosen[inverse]
        seed = np.zeros(len(unique), dtype=bool)
        np.logical_or.at(seed, inverse[in_batch], pool_from[in_batch] < 0)
        taken_cell, taken_from = pool_cell[in_batch], pool_from[in_batch]
        sent = taken_from >= 0
        return (
            unique[chosen],
            pool_cell[~in_batch],
            pool_from[~in_batch],
            taken_cell[sent],
            taken_from[sent],
            seed[chosen],
        )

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
        cells and the visited mixed cells touching them get the target ``max(min_slack, uncertainty / ratio)``, so
        the next flood splits them (refinement guided by counterexamples).
        """
        chain = np.unique(np.concatenate([np.asarray(self.escape_chain(c), dtype=np.int64) for c in cells]))
        _, ring = self.neighbours(chain)
        around = np.unique(np.concatenate([chain, ring]))
        around = around[(self.visit[around] == self.passes) & (self.child[around] < 0)]
        refine = around[(self.status[around] == CellStatus.MIXED) & (self.uncertainty[around] > min_slack)]
        refine = refine[self.splittable(refine)]
        measure = self.depth[refine] if DEPTH else self.uncertainty[refine]
        self.target[refine] = np.maximum(min_slack, np.minimum(self.target[refine], measure / ratio))
        return len(refine)

    def escape_chain(self, cell: int) -> list[int]:
        """The cells the flood went through from the start to ``cell`` (its witness of a leak)."""
        chain, seen = [int(cell)], {int(cell)}
        while self.via[chain[-1]] >= 0 and self.via[chain[-1]] not in seen:
            chain.append(int(self.via[chain[-1]]))
            seen.add(chain[-1])
        return chain[::-1]
