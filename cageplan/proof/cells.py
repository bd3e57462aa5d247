"""Cells of the object's configuration space: translation boxes times rotation cells.

A cell is a product ``B x Q``: ``B`` an axis-aligned box of object-centre
positions (centre ``t``, half-diagonal ``h``) and ``Q`` a set of orientations
inside the ball of angular radius ``θ`` about a centre orientation ``R``
(rotation angle distance). Every point ``x`` of the object then stays within
``h + 2 sin(θ/2) |x| <= h + θ |x|`` of where it is at the centre pose.

Rotation grids
--------------
The orientations live in one of three spaces, chosen from the object's
symmetry (:func:`rotation_grid_for`):

- :attr:`RotationKind.NONE`: a sphere; every orientation is the same object.
- :attr:`RotationKind.S2`: an object symmetric about its local z axis (torus,
  cylinder, capsule, cone); only the axis direction ``u = R e_z`` matters.
  Cells are the cube-on-S² grid: the six faces ``u_k = ±1`` of the cube
  ``[-1, 1]³``, each a square of facet coordinates subdivided into four per
  level, projected radially onto the sphere. With a half-turn symmetry
  across the axis (``u ~ -u``) the three faces ``u_k = +1`` suffice.
- :attr:`RotationKind.SO3`: the cube-on-S³ grid: unit quaternions ``q ~ -q``,
  the four facets ``q_k = +1`` of the hypercube ``[-1, 1]⁴``, each a cube of
  facet coordinates subdivided into eight per level, projected radially.

Covering: a unit vector ``u`` with largest component ``|u_k|`` lies, after the
sign change the symmetry allows, on the ray through ``u / |u_k|``, whose facet
coordinates are in ``[-1, 1]``; the facets therefore cover the sphere, and the
children of a cell (a split square or cube) cover the cell.

Covering radius: on a facet cell (a convex polytope of the hyperplane
``v_k = 1``, away from the origin), the angle to the centre ray is
quasi-convex (its sublevel sets are convex cones for angles below π/2), so
its maximum is reached at a vertex. The cell's radius is therefore the
largest angle between the centre direction and the vertex directions: exactly
the covering radius of the cell, not an estimate. On S³ a quaternion angle
``α`` is a rotation angle ``2 α``.

Discrete symmetry (SO3)
-----------------------
An object that a finite group ``G`` of rotations maps onto itself (a box: the
half-turns about its axes; a cube: the 24 rotations of the octahedral group)
looks the same at ``R`` and ``R g``. Only a fundamental domain
``F = {q : |q_w| >= |<q, g>| for all g}`` needs covering (every orbit
``q G`` has its element nearest the identity in ``F``). A child cell is
dropped when a ``g`` is strictly nearer than the identity on all its vertices
(both sides are linear in the facet coordinates, so the inequality then holds
on the whole cell, which misses ``F``); the kept cells cover ``F``. Two cells
may touch across the domain's boundary: their adjacency takes the minimum
distance over the group (:meth:`RotationGrid.adjacent`).
"""

from __future__ import annotations

import enum
import logging
from dataclasses import dataclass

import numpy as np

log = logging.getLogger(__name__)

#: Integer units per facet side (facet coordinates -1..1) at the finest rotation level.
ROTATION_UNITS = 1 << 20
#: Integer units per root-box side at the finest translation level.
TRANSLATION_UNITS = 1 << 30
#: Safety margin of the fundamental-domain test: a cell is dropped only when another group element is nearer by
#: at least this much on every vertex, so rounding can never drop a cell that meets the domain.
DOMAIN_MARGIN = 1e-9
#: Margin (radians) added to the sum of two cells' radii in the adjacency test, against rounding.
ADJACENCY_MARGIN = 1e-9


class RotationKind(enum.Enum):
    """Which orientations distinguish the object."""

    NONE = "none"  #: a sphere: no rotation cells
    S2 = "s2"  #: axially symmetric: the axis direction only
    SO3 = "so3"  #: full rotations (modulo a finite symmetry group)


# -- quaternions ---------------------------------------------------------------------------------------------------
def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton products of ``(w, x, y, z)`` quaternions, broadcast over leading axes.

    Parameters
    ----------
    a, b : (..., 4) float

    Returns
    -------
    product : (..., 4) float
    """
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[..., 0] = aw * bw - ax * bx - ay * by - az * bz
    out[..., 1] = aw * bx + ax * bw + ay * bz - az * by
    out[..., 2] = aw * by - ax * bz + ay * bw + az * bx
    out[..., 3] = aw * bz + ax * by - ay * bx + az * bw
    return out


def quat_matrices(quats: np.ndarray) -> np.ndarray:
    """Rotation matrices of unit quaternions.

    Parameters
    ----------
    quats : (n, 4) float

    Returns
    -------
    matrices : (n, 3, 3) float
    """
    w, x, y, z = quats.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1),
        ],
        axis=1,
    )


def axis_matrices(directions: np.ndarray) -> np.ndarray:
    """Rotations taking the local z axis to each direction (the smallest such rotation).

    Parameters
    ----------
    directions : (n, 3) float
        Unit vectors.

    Returns
    -------
    matrices : (n, 3, 3) float
    """
    u = np.asarray(directions, dtype=np.float64)
    # Quaternion of the half-way rotation z -> u: (1 + u_z, -u_y, u_x, 0) normalised; at u = -z use a half-turn about x.
    q = np.column_stack([1.0 + u[:, 2], -u[:, 1], u[:, 0], np.zeros(len(u))])
    norm = np.linalg.norm(q, axis=1)
    flipped = norm < 1e-12
    q[flipped] = [0.0, 1.0, 0.0, 0.0]
    norm[flipped] = 1.0
    return quat_matrices(q / norm[:, None])


# -- symmetry groups (right multiplication: the object at R g is the object at R) -----------------------------------
def _normalised(rows) -> np.ndarray:
    rows = np.asarray(rows, dtype=np.float64)
    return rows / np.linalg.norm(rows, axis=1, keepdims=True)


def half_turns_group() -> np.ndarray:
    """The identity and the half-turns about x, y and z (Klein four-group): a box with three different extents.

    Returns
    -------
    group : (4, 4) float
    """
    return np.eye(4)


def square_prism_group(axis: int) -> np.ndarray:
    """The eight rotations of a box with a square cross-section normal to ``axis`` (dihedral group D4).

    Returns
    -------
    group : (8, 4) float
    """
    s = np.sqrt(0.5)
    a = 1 + axis
    b, c = [k for k in (1, 2, 3) if k != a]
    rows = np.zeros((8, 4))
    rows[0, 0] = 1.0  # identity
    rows[1, 0], rows[1, a] = s, s  # quarter-turns about the axis
    rows[2, 0], rows[2, a] = s, -s
    rows[3, a] = 1.0  # half-turn about the axis
    rows[4, b] = 1.0  # half-turns about the two other box axes
    rows[5, c] = 1.0
    rows[6, b], rows[6, c] = s, s  # half-turns about the diagonals of the square
    rows[7, b], rows[7, c] = s, -s
    return rows


def octahedral_group() -> np.ndarray:
    """The 24 rotations of a cube, as unit quaternions.

    Returns
    -------
    group : (24, 4) float
    """
    rows = [list(row) for row in np.eye(4)]  # identity, half-turns about the axes
    rows += [[0.5, sx * 0.5, sy * 0.5, sz * 0.5] for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]
    for a in (1, 2, 3):
        for sign in (1, -1):
            row = [1.0, 0.0, 0.0, 0.0]
            row[a] = sign
            rows.append(row)  # quarter-turns about the axes
    for a, b in ((1, 2), (1, 3), (2, 3)):
        for sign in (1, -1):
            row = [0.0, 0.0, 0.0, 0.0]
            row[a], row[b] = 1.0, sign
            rows.append(row)  # half-turns about the edge axes
    return _normalised(rows)


# -- grids ---------------------------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class RotationGrid:
    """A hierarchical grid over the object's distinguishable orientations.

    Cells are integer boxes of facet coordinates: facet ``f`` (which component
    is fixed, and its sign on S²), ``lo`` and ``size`` in :data:`ROTATION_UNITS`
    (``-1 + 2 lo / ROTATION_UNITS`` is the lower facet coordinate).

    Attributes
    ----------
    kind : RotationKind
    group : (g, 4) float
        SO3: the symmetry group (right multiplication), identity first.
    flip : bool
        S2: the object is symmetric under ``u -> -u`` (a half-turn across its axis).
    """

    kind: RotationKind
    group: np.ndarray = None
    flip: bool = False

    # -- layout -----------------------------------------------------------------------------------------------------
    @property
    def dims(self) -> int:
        """Facet coordinates per cell (0, 2 or 3)."""
        return {RotationKind.NONE: 0, RotationKind.S2: 2, RotationKind.SO3: 3}[self.kind]

    @property
    def order(self) -> int:
        """Size of the symmetry the grid quotients out (1 for none; 2 for a flipped axis)."""
        if self.kind is RotationKind.SO3:
            return len(self.group)
        return 2 if self.kind is RotationKind.S2 and self.flip else 1

    def _contains_half_turns(self) -> bool:
        if self.kind is not RotationKind.SO3 or len(self.group) < 4:
            return False
        return all(np.any(np.abs(np.abs(self.group @ axis) - 1.0) < 1e-12) for axis in np.eye(4)[1:])

    def root_facets(self) -> list[int]:
        """Facets of the roots: all of them, or the ``q_w = 1`` facet alone when the half-turns are symmetries.

        With the half-turns ``i, j, k`` in the group the fundamental domain
        lies in the cone ``|q_w| >= |q_x|, |q_y|, |q_z|`` (right products with
        them permute the components), which is the ``w`` facet.
        """
        if self.kind is RotationKind.NONE:
            return [0]
        if self.kind is RotationKind.S2:
            return [0, 1, 2] if self.flip else [0, 1, 2, 3, 4, 5]
        return [0] if self._contains_half_turns() else [0, 1, 2, 3]

    def facet_points(self, facets: np.ndarray, coords: np.ndarray) -> np.ndarray:
        """Points on the cube's facets (not normalised) from facet coordinates.

        Parameters
        ----------
        facets : (n,) int
        coords : (n, d) float
            Facet coordinates in ``[-1, 1]``.

        Returns
        -------
        points : (n, 3) or (n, 4) float
        """
        n = len(facets)
        if self.kind is RotationKind.S2:
            axis, sign = facets % 3, np.where(facets < 3, 1.0, -1.0)
            points = np.zeros((n, 3))
            others = np.array([[1, 2], [0, 2], [0, 1]])[axis]
            points[np.arange(n), axis] = sign
            points[np.arange(n)[:, None], others] = coords
            return points
        points = np.zeros((n, 4))
        others = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])[facets]
        points[np.arange(n), facets] = 1.0
        points[np.arange(n)[:, None], others] = coords
        return points

    def _vertex_points(self, facets: np.ndarray, lo: np.ndarray, size: np.ndarray) -> np.ndarray:
        """The facet points of every cell's vertices: (n, 2**d, 3 or 4)."""
        d = self.dims
        corners = np.array(np.meshgrid(*[[0, 1]] * d, indexing="ij")).reshape(d, -1).T  # (2**d, d)
        units = lo[:, None, :] + corners[None] * size[:, None, None]
        coords = -1.0 + 2.0 * units / ROTATION_UNITS
        n, m = coords.shape[:2]
        return self.facet_points(np.repeat(facets, m), coords.reshape(n * m, d)).reshape(n, m, -1)

    def centres(self, facets: np.ndarray, lo: np.ndarray, size: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Centre directions (S2) or quaternions (SO3) of cells and their exact covering radii.

        Parameters
        ----------
        facets : (n,) int
        lo : (n, d) int
        size : (n,) int

        Returns
        -------
        centres : (n, 3) or (n, 4) float
            Unit vectors.
        theta : (n,) float
            Largest rotation angle between the centre orientation and any orientation of the cell.
        """
        n = len(facets)
        if self.kind is RotationKind.NONE:
            return np.zeros((n, 0)), np.zeros(n)
        coords = -1.0 + 2.0 * (lo + 0.5 * size[:, None]) / ROTATION_UNITS
        centre = self.facet_points(facets, coords)
        centre /= np.linalg.norm(centre, axis=1, keepdims=True)
        vertices = self._vertex_points(facets, lo, size)
        vertices /= np.linalg.norm(vertices, axis=2, keepdims=True)
        cosine = np.clip(np.einsum("nmk,nk->nm", vertices, centre).min(axis=1), -1.0, 1.0)
        angle = np.arccos(cosine)
        # Quasi-convexity puts the largest angle at a vertex; a quaternion angle is half a rotation angle.
        return centre, (2.0 * angle if self.kind is RotationKind.SO3 else angle)

    def children(self, facets: np.ndarray, lo: np.ndarray, size: np.ndarray) -> tuple:
        """The children of cells (each split in half along every facet coordinate), minus those outside the domain.

        Returns
        -------
        parent : (k,) int
            Index of each child's parent in the input.
        facets : (k,) int
        lo : (k, d) int
        size : (k,) int
        """
        d = self.dims
        corners = np.array(np.meshgrid(*[[0, 1]] * d, indexing="ij")).reshape(d, -1).T
        half = size // 2
        child_lo = (lo[:, None, :] + corners[None] * half[:, None, None]).reshape(-1, d)
        parent = np.repeat(np.arange(len(facets)), len(corners))
        child_facets, child_size = facets[parent], half[parent]
        keep = self.in_domain(child_facets, child_lo, child_size)
        return parent[keep], child_facets[keep], child_lo[keep], child_size[keep]

    def in_domain(self, facets: np.ndarray, lo: np.ndarray, size: np.ndarray) -> np.ndarray:
        """False for SO3 cells that miss the fundamental domain (see the module docstring)."""
        if self.kind is not RotationKind.SO3 or len(self.group) == 1:
            return np.ones(len(facets), dtype=bool)
        vertices = self._vertex_points(facets, lo, size)  # (n, 8, 4), not normalised: the test is homogeneous
        own = np.abs(vertices[:, :, 0])
        dots = np.einsum("nmk,gk->ngm", vertices, self.group[1:])  # (n, g, 8)
        nearer = (dots >= own[:, None, :] + DOMAIN_MARGIN).all(axis=2) | (-dots >= own[:, None, :] + DOMAIN_MARGIN).all(
            axis=2
        )
        return ~nearer.any(axis=1)

    # -- point location ---------------------------------------------------------------------------------------------
    def representative(self, rotation: np.ndarray) -> tuple[int, np.ndarray]:
        """The facet and facet coordinates of an orientation's representative in the grid.

        Parameters
        ----------
        rotation : (3, 3) float

        Returns
        -------
        facet : int
        coords : (d,) float
        """
        from ..geometry.transforms import matrix_to_quat

        if self.kind is RotationKind.NONE:
            return 0, np.zeros(0)
        if self.kind is RotationKind.S2:
            u = np.asarray(rotation, dtype=np.float64)[:, 2]
            k = int(np.argmax(np.abs(u)))
            if u[k] < 0 and self.flip:
                u = -u
            facet = k if u[k] > 0 else k + 3
            coords = np.delete(u / abs(u[k]), k)
            return facet, np.clip(coords, -1.0, 1.0)
        q = matrix_to_quat(rotation)
        orbit = quat_multiply(q[None, :], self.group)
        q = orbit[int(np.argmax(np.abs(orbit[:, 0])))]  # the element nearest the identity lies in the domain
        k = int(np.argmax(np.abs(q))) if len(self.root_facets()) > 1 else 0
        q = q if q[k] > 0 else -q
        return k, np.clip(np.delete(q / q[k], k), -1.0, 1.0)

    def contains(self, facets: np.ndarray, lo: np.ndarray, size: np.ndarray, facet: int, coords: np.ndarray):
        """Whether cells contain the point of facet coordinates ``coords`` on ``facet``."""
        if self.kind is RotationKind.NONE:
            return np.ones(len(facets), dtype=bool)
        units = (np.asarray(coords) + 1.0) * 0.5 * ROTATION_UNITS
        inside = (lo <= units + 1e-6) & (units <= lo + size[:, None] + 1e-6)
        return (facets == facet) & inside.all(axis=1)

    # -- adjacency --------------------------------------------------------------------------------------------------
    def adjacent(
        self, a: np.ndarray, theta_a: np.ndarray, b: np.ndarray, theta_b: np.ndarray, inner: np.ndarray | None = None
    ) -> np.ndarray:
        """Whether two cells' balls meet, modulo the symmetry: a superset of the cells that touch.

        Parameters
        ----------
        a, b : (n, 3) or (n, 4) float
            Centres (see :meth:`centres`).
        theta_a, theta_b : (n,) float
        inner : (n,) bool, optional
            Pairs where both cells' balls lie inside the fundamental domain (:meth:`inner`): only the identity can
            join them (the images of one ball lie in the other tiles of the domain, which the other ball misses).

        Returns
        -------
        adjacent : (n,) bool
        """
        if self.kind is RotationKind.NONE:
            return np.ones(len(a), dtype=bool)
        reach = theta_a + theta_b + ADJACENCY_MARGIN
        dot = np.einsum("nk,nk->n", a, b)
        if self.kind is RotationKind.S2:
            # arccos(dot) <= reach  <=>  dot >= cos(reach), with the reach capped at π
            return (np.abs(dot) if self.flip else dot) >= np.cos(np.minimum(reach, np.pi))
        # a rotation angle 2 arccos|<a, b>| <= reach  <=>  |<a, b>| >= cos(reach / 2)
        limit = np.cos(np.minimum(0.5 * reach, 0.5 * np.pi))
        ok = np.abs(dot) >= limit
        if len(self.group) > 1:
            test = ~ok if inner is None else ~ok & ~inner
            if test.any():
                # <a, b g> = Re(a conj(g) conj(b)) = Re(conj(b) a conj(g)) = <conj(b) a, g>: one product per pair
                relative = quat_multiply(b[test] * np.array([1.0, -1.0, -1.0, -1.0]), a[test])
                ok[test] = np.abs(relative @ self.group[1:].T).max(axis=1) >= limit[test]
        return ok

    def facet_adjacent(
        self,
        facet_a: np.ndarray,
        lo_a: np.ndarray,
        size_a: np.ndarray,
        facet_b: np.ndarray,
        lo_b: np.ndarray,
        size_b: np.ndarray,
        inner: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """The exact test for pairs of cells on one facet, where it applies.

        The radial projection is one-to-one on a facet, so two cells of one facet meet on the sphere iff their
        closed integer boxes meet. Modulo the symmetry that is also when they meet as orientations, if no
        symmetry maps a point of the facet to another point of it: true for ``u ~ -u`` and ``q ~ -q`` (the image
        has the facet's fixed component negated), and for a group when both balls lie inside the fundamental
        domain (``inner``: then only the identity joins them, see :meth:`adjacent`). Elsewhere
        :meth:`adjacent`'s ball test decides.

        Parameters
        ----------
        facet_a, facet_b : (n,) int
        lo_a, lo_b : (n, d) int
        size_a, size_b : (n,) int
        inner : (n,) bool

        Returns
        -------
        decided : (n,) bool
            Pairs the exact test applies to.
        adjacent : (n,) bool
            Its answer (meaningful where decided).
        """
        decided = facet_a == facet_b
        if self.kind is RotationKind.SO3 and len(self.group) > 1:
            decided &= inner
        meet = np.ones(len(facet_a), dtype=bool)
        for k in range(self.dims):
            meet &= lo_a[:, k] <= lo_b[:, k] + size_b
            meet &= lo_b[:, k] <= lo_a[:, k] + size_a
        return decided, meet

    def axial_keys(self, centres: np.ndarray, axis: np.ndarray) -> np.ndarray:
        """What :meth:`axial_adjacent` compares, per cell: the angle from the axis (S2, folded by the flip), the
        quaternion (SO3), nothing (none).

        Parameters
        ----------
        centres : (n, 3) or (n, 4) float
        axis : (3,) float
            Unit vector.

        Returns
        -------
        keys : (n, 1) or (n, 4) float
        """
        if self.kind is RotationKind.NONE:
            return np.zeros((len(centres), 1))
        if self.kind is RotationKind.SO3:
            return np.asarray(centres, dtype=np.float64)
        along = centres @ axis
        if self.flip:
            along = np.abs(along)
        # atan2 is accurate near the axis, where an arccos of a rounded cosine is not
        return np.arctan2(np.linalg.norm(np.cross(centres, axis), axis=1), along)[:, None]

    def axial_adjacent(
        self, key_a: np.ndarray, theta_a: np.ndarray, key_b: np.ndarray, theta_b: np.ndarray, axis: np.ndarray
    ) -> np.ndarray:
        """Whether some turn ``Z_φ`` about ``axis`` makes two cells' balls meet, modulo the symmetry.

        A superset of the pairs ``Z_φ Q_a ∩ Q_b ≠ ∅`` (:mod:`cageplan.proof.symmetry`).

        - S2: the angle between ``Z_φ u`` and ``v`` is smallest, over ``φ``, at the difference of their angles from
          the axis, ``|α - β|``; with the flip ``u ~ -u`` the angles are folded into ``[0, π/2]`` first
          (``min(|α - β|, |α + β - π|) = |α' - β'|`` for ``α' = min(α, π - α)``).
        - SO3: the quaternion of ``Z_φ R`` is ``z_φ q`` with ``z_φ = (cos(φ/2), sin(φ/2) n)``; so
          ``<z_φ q, p> = cos(φ/2) <q, p> + sin(φ/2) <n q, p>``, whose largest modulus over ``φ`` is
          ``sqrt(<q, p>² + <n q, p>²)``; it is maximised over the group as in :meth:`adjacent`.

        Parameters
        ----------
        key_a, key_b : (n, k) float
            :meth:`axial_keys` of the cells.
        theta_a, theta_b : (n,) float
        axis : (3,) float
            Unit vector.

        Returns
        -------
        adjacent : (n,) bool
        """
        if self.kind is RotationKind.NONE:
            return np.ones(len(key_a), dtype=bool)
        reach = theta_a + theta_b + ADJACENCY_MARGIN
        if self.kind is RotationKind.S2:
            return np.abs(key_a[:, 0] - key_b[:, 0]) <= reach
        n = np.concatenate([[0.0], np.asarray(axis, dtype=np.float64)])
        turned = quat_multiply(n[None, :], key_a)  # n q
        best = np.zeros(len(key_a))
        for g in self.group:
            ag, ng = quat_multiply(key_a, g[None, :]), quat_multiply(turned, g[None, :])
            best = np.maximum(best, np.hypot(np.einsum("nk,nk->n", ag, key_b), np.einsum("nk,nk->n", ng, key_b)))
        return best >= np.cos(np.minimum(0.5 * reach, 0.5 * np.pi))

    def inner(self, centres: np.ndarray, theta: np.ndarray) -> np.ndarray:
        """Whether each cell's ball lies in the interior of the fundamental domain (SO3 with a symmetry group).

        The domain is bounded by the bisectors ``<q, 1 - s g> = 0`` (``s = ±1``): the ball of angular radius
        ``θ/2`` about a unit quaternion ``c`` on the identity's side stays inside when
        ``<c, 1 - s g> / |1 - s g| >= sin(θ/2)`` for every ``g`` and ``s``.
        """
        if self.kind is not RotationKind.SO3 or len(self.group) == 1:
            return np.zeros(len(centres), dtype=bool)
        normals = []
        for g in self.group[1:]:
            for sign in (1.0, -1.0):
                n = np.array([1.0, 0.0, 0.0, 0.0]) - sign * g
                normals.append(n / np.linalg.norm(n))
        normals = np.asarray(normals)
        side = np.where(centres[:, :1] < 0, -centres, centres)
        return (side @ normals.T).min(axis=1) >= np.sin(np.minimum(0.5 * theta, 0.5 * np.pi)) + 1e-12

    def distance(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Rotation angle between cell centres, minimised over the symmetry.

        Parameters
        ----------
        a, b : (n, 3) or (n, 4) float

        Returns
        -------
        angle : (n,) float
        """
        if self.kind is RotationKind.NONE:
            return np.zeros(len(a))
        if self.kind is RotationKind.S2:
            dot = np.einsum("nk,nk->n", a, b)
            return np.arccos(np.clip(np.abs(dot) if self.flip else dot, -1.0, 1.0))
        if len(self.group) == 1:
            dot = np.abs(np.einsum("nk,nk->n", a, b))
        else:
            # <a, b g> = Re(a conj(g) conj(b)) = Re(conj(b) a conj(g)) = <conj(b) a, g>: one product per pair
            relative = quat_multiply(b * np.array([1.0, -1.0, -1.0, -1.0]), a)
            dot = np.abs(relative @ self.group.T).max(axis=1)
        return 2.0 * np.arccos(np.clip(dot, -1.0, 1.0))

    def matrices(self, centres: np.ndarray) -> np.ndarray:
        """Rotation matrices of cell centres (for S2: the smallest rotation taking z to the direction).

        Returns
        -------
        matrices : (n, 3, 3) float
        """
        if self.kind is RotationKind.NONE:
            return np.broadcast_to(np.eye(3), (len(centres), 3, 3))
        if self.kind is RotationKind.S2:
            return axis_matrices(centres)
        return quat_matrices(centres)


def rotation_grid_for(shape) -> RotationGrid:
    """The rotation grid a shape's symmetry allows.

    Primitives get the group of their kind, other kinds none (a mesh's own group:
    :func:`~cageplan.proof.mesh_symmetry.object_rotation_grid`).

    Parameters
    ----------
    shape : Shape
        In its centred frame (primitives are centred, with their axis along local z).

    Returns
    -------
    grid : RotationGrid
    """
    if shape.kind == "sphere":
        return RotationGrid(RotationKind.NONE)
    if shape.kind in ("torus", "cylinder", "capsule"):
        return RotationGrid(RotationKind.S2, flip=True)
    if shape.kind == "cone":
        return RotationGrid(RotationKind.S2, flip=False)
    if shape.kind == "box":
        extents = np.asarray(shape.param("extents"), dtype=np.float64)
        equal = np.isclose(extents[:, None], extents[None, :], rtol=0.0, atol=0.0)
        if equal.all():
            return RotationGrid(RotationKind.SO3, group=octahedral_group())
        pairs = [(a, b) for a in range(3) for b in range(a + 1, 3) if equal[a, b]]
        if pairs:
            odd = ({0, 1, 2} - set(pairs[0])).pop()
            return RotationGrid(RotationKind.SO3, group=square_prism_group(odd))
        return RotationGrid(RotationKind.SO3, group=half_turns_group())
    return RotationGrid(RotationKind.SO3, group=np.array([[1.0, 0.0, 0.0, 0.0]]))


@dataclass(frozen=True, eq=False)
class TranslationFrame:
    """The root box of object-centre positions: a cube of half-width ``half`` about ``centre``.

    Translation cells are integer boxes in :data:`TRANSLATION_UNITS` of the root side.

    Attributes
    ----------
    centre : (3,) float
    half : float
    """

    centre: np.ndarray
    half: float

    @property
    def unit(self) -> float:
        return 2.0 * self.half / TRANSLATION_UNITS

    def bounds(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World boxes of integer cells.

        Parameters
        ----------
        lo, hi : (n, 3) int

        Returns
        -------
        lower, upper : (n, 3) float
        """
        origin = self.centre - self.half
        return origin + lo * self.unit, origin + hi * self.unit

    def contains(self, lo: np.ndarray, hi: np.ndarray, point: np.ndarray) -> np.ndarray:
        """Whether cells contain a world point (boundary included)."""
        units = (np.asarray(point, dtype=np.float64) - (self.centre - self.half)) / self.unit
        return ((lo <= units + 1e-6) & (units <= hi + 1e-6)).all(axis=1)
