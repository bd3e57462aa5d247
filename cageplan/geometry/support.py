"""Support functions of the solids FCL sees, for directional conservative advancement.

The support function of a set ``S`` is ``h_S(d) = max_{x in S} d . x``. For a
unit direction ``n`` and two sets ``A`` and ``B``, ``min_B n.x - max_A n.x``
is the width of the slab between them along ``n``: when it is positive, the
plane between them separates them, and it stays a separating plane as long
as no point of ``A`` advances farther than that width along ``n``
(:mod:`cageplan.certify`).

:func:`cageplan.world.fcl_parts` builds one :class:`Support` beside each FCL
geometry, from the *same* parameters and vertices FCL uses. It must never under-estimate ``h``: a tessellation drawn
inside a curved solid would. So the curved primitives have closed forms, BVH
meshes and convex pieces use their own vertices (the maximum of a linear
function over triangles is at a vertex, and a surface lies inside the hull of
its vertices), and a kind without a known support gets none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .shapes import Shape


@dataclass(frozen=True)
class Support:
    """The support function of one FCL geometry, in the geometry's local frame.

    Attributes
    ----------
    kind : str
        ``"vertices"`` or a primitive kind (``box``, ``sphere``, ``cylinder``, ``capsule``, ``cone``).
    data : (n, 3) float or (k,) float
        The vertices, or the primitive's parameters (half extents; radius; radius and half height).
    radius : float
        The largest distance of a point of the geometry from its local origin.
    """

    kind: str
    data: np.ndarray
    radius: float

    def value(self, direction: np.ndarray) -> float:
        """``h(d) = max_x d . x`` over the geometry, for a local ``(3,)`` direction ``d``."""
        d = direction
        k, p = self.kind, self.data
        if k == "vertices":
            return float(np.max(p @ d))
        if k == "box":
            return float(abs(d[0]) * p[0] + abs(d[1]) * p[1] + abs(d[2]) * p[2])
        if k == "sphere":
            return float(p[0] * np.sqrt(d @ d))
        if k == "cylinder":  # axis z, radius p[0], half height p[1]
            return float(p[0] * np.hypot(d[0], d[1]) + p[1] * abs(d[2]))
        if k == "capsule":
            return float(p[0] * np.sqrt(d @ d) + p[1] * abs(d[2]))
        if k == "cone":  # FCL: base disc at z = -h/2, apex at z = +h/2
            return float(max(p[1] * d[2], -p[1] * d[2] + p[0] * np.hypot(d[0], d[1])))
        raise ValueError(f"unknown support kind {k!r}")


def primitive_support(kind: str, shape: Shape) -> Support:
    """The exact support of an FCL primitive made from ``shape``'s parameters (box, sphere, cylinder, capsule, cone)."""
    if kind == "box":
        half = 0.5 * np.asarray(shape.param("extents"), dtype=np.float64)
        return Support("box", half, float(np.linalg.norm(half)))
    if kind == "sphere":
        r = float(shape.param("radius"))
        return Support("sphere", np.array([r]), r)
    if kind in ("cylinder", "capsule", "cone"):
        r, half = float(shape.param("radius")), 0.5 * float(shape.param("height"))
        reach = {"cylinder": np.hypot(r, half), "capsule": r + half, "cone": max(half, np.hypot(r, half))}[kind]
        return Support(kind, np.array([r, half]), float(reach))
    raise ValueError(f"no primitive support for kind {kind!r}")


def vertex_support(vertices) -> Support:
    """The support of a convex polytope or BVH surface: the maximum over its ``(n, 3)`` vertices."""
    v = np.ascontiguousarray(vertices, dtype=np.float64)
    return Support("vertices", v, float(np.sqrt((v * v).sum(axis=1).max())))
