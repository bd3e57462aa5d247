"""``type: vertex-vertex | vertex-face | edge-edge``: two curved effectors on an antipodal element pair.

The pair (see :mod:`cageplan.geometry.hull`) is found on the object's convex
hull in the object's frame and carried to the world by ``object_pose``, so
placement is right for any pose. Each effector's contact frame is put on
its side's label (z along the inward normal, towards the object):

- vertex–vertex: cups or rings, both axes on the pair line;
- vertex–face: a cup or ring on the vertex, a plate on the face;
- edge–edge: half-cylinders, each along its edge, opening towards the object.

An effector that cuts into the object at its label (a cup around a blunt
corner) backs off along its axis until it just touches; one that does not
reach the object (a ring around a vertex) advances until it touches. ``s`` is
the distance between the two effectors' contact points, so
``contact_separation`` is the pair's length plus those signed offsets (the
pair's length for cups on sharp vertices, and for plates).
For ``s`` above it, each effector moves back by half the excess.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from ..analytic.pairs import EdgeSpan, Trough, cup_pair_caged_max, cup_plate_caged_max, trough_pair_caged_max
from ..bisection import bisect_transition, step_until_fails
from ..geometry.hull import element_pairs
from ..geometry.transforms import pose_matrix
from ..probes import DEFAULT_PROBES, SLIDE_PROBES
from ..scene import Body, CageFamily, centred_object
from .base import CageParams, build_error, static_bodies

log = logging.getLogger(__name__)

#: Effector kinds each side of a pair type accepts.
SIDE_KINDS = {
    "vertex-vertex": (("hemispherical_cup", "torus_ring"), ("hemispherical_cup", "torus_ring")),
    "vertex-face": (("hemispherical_cup", "torus_ring"), ("plate",)),
    "edge-edge": (("half_cylinder", "cylinder"), ("half_cylinder", "cylinder")),
}


@dataclass(frozen=True)
class PairFamily(CageFamily):
    """Two effectors on an element pair, symmetric about the pair's middle."""

    contact_frames: tuple = ()  # world (4, 4) frame of each effector at contact
    effector_shapes: tuple = ()  # (name, Shape, offset (4, 4))
    pair: object = None
    pair_index: int = 0

    def effectors_at(self, separation: float) -> tuple:
        back_off = 0.5 * (separation - self.contact_separation)
        bodies = []
        for frame, (name, shape, offset) in zip(self.contact_frames, self.effector_shapes):
            bodies.append(Body(name, shape, frame @ pose_matrix([0.0, 0.0, -back_off]) @ offset))
        return tuple(bodies)

    def probe_kinds(self) -> tuple:
        # measured: in the committed edge-edge rows only lifted slides ever escaped first (docs/architecture.md §5)
        return SLIDE_PROBES if getattr(self.pair, "kind", "") == "edge-edge" else DEFAULT_PROBES

    def probe_axes(self) -> tuple:
        # the pair's normal, each effector's axis, and the directions across them
        normal = self.contact_frames[0][:3, 2]
        axes = [normal]
        for frame in self.contact_frames:
            axes += [frame[:3, 0], frame[:3, 1]]
        return tuple(np.array(a, dtype=np.float64) for a in axes)


@dataclass(frozen=True)
class PairParams(CageParams):
    """A pair entry, parsed.

    Attributes
    ----------
    kind : str
        ``vertex-vertex``, ``vertex-face`` or ``edge-edge``.
    effectors : tuple of EffectorSpec
        One per side, each of a kind that side accepts.
    pair : str or int
        ``"auto"`` or the index of the pair among the object's pairs of ``kind``.
    """

    kind: str = "vertex-vertex"
    effectors: tuple = ()
    pair: object = "auto"


class PairCageType:
    """One pair cage type (a :class:`~cageplan.cages.base.CageType` registry entry)."""

    keys = ("effectors", "pair")
    required = ("effectors",)

    def __init__(self, kind: str):
        self.name = kind
        self.kind = kind

    def parse(self, problems, path, raw) -> PairParams | None:
        from ..effectors import load_effector

        raw_effectors = raw.get("effectors")
        if not (isinstance(raw_effectors, list) and len(raw_effectors) == 2):
            problems.add(f"{path}.effectors", f"must be a list of two effector files, got {raw_effectors!r}")
            return None
        effectors = [load_effector(problems, f"{path}.effectors[{i}]", value) for i, value in enumerate(raw_effectors)]
        for side, effector in enumerate(effectors):
            allowed = SIDE_KINDS[self.kind][side]
            if effector is not None and effector.kind not in allowed:
                problems.add(
                    f"{path}.effectors[{side}]",
                    f"a {self.kind} cage needs {' or '.join(allowed)} on this side, got {effector.kind} "
                    f"({effector.path.name})",
                )
                effectors[side] = None
        choice = raw.get("pair", "auto")
        if choice != "auto" and (isinstance(choice, bool) or not isinstance(choice, int) or choice < 0):
            problems.add(f"{path}.pair", f"must be 'auto' or a pair index >= 0, got {choice!r}")
            return None
        if any(e is None for e in effectors):
            return None
        return PairParams(path=path, kind=self.kind, effectors=tuple(effectors), pair=choice)

    def build(self, params: PairParams, obj, object_pose, environment) -> PairFamily:
        path, effectors, choice = params.path, params.effectors, params.pair
        vertices = obj.shape.local_vertices()
        pairs = [p for p in element_pairs(vertices) if p.kind == self.kind]
        if not pairs:
            raise build_error(f"{path}.type", f"object {obj.name!r} has no {self.kind} pair on its convex hull")
        if choice == "auto":
            separations = [p.separation for p in pairs]
            index = int(np.argmax(separations) if self.kind == "vertex-vertex" else np.argmin(separations))
        elif choice >= len(pairs):
            raise build_error(
                f"{path}.pair",
                f"object {obj.name!r} has {len(pairs)} {self.kind} pairs (0..{len(pairs) - 1}), got {choice}",
            )
        else:
            index = choice
        pair = pairs[index]
        body = centred_object(obj.name, obj.shape, object_pose)
        frames = [object_pose @ label.frame for label in pair.labels]
        shapes = [
            (f"{self.kind.split('-')[side]}-effector{side + 1}", e.shape, e.offset) for side, e in enumerate(effectors)
        ]
        back_offs = [
            _touching_offset(body, frames[k], shapes[k][1], shapes[k][2], f"{path}.effectors[{k}]") for k in range(2)
        ]
        # fold each back-off into its frame so that s = contact_separation touches on both sides
        frames = [frames[k] @ pose_matrix([0.0, 0.0, -back_offs[k]]) for k in range(2)]
        contact = float(pair.separation + sum(back_offs))
        analytic = {"pair_length": float(pair.separation)}
        radii = [e.params["radius"] if e.kind == "hemispherical_cup" else None for e in effectors]
        if (
            self.kind == "vertex-vertex"
            and None not in radii
            and max(abs(b) for b in back_offs) <= 1e-5 * pair.separation
        ):
            bound = cup_pair_caged_max(pair.separation, radii[0], radii[1])
            if bound is not None:
                analytic["analytic_caged_max"] = bound
        if self.kind == "vertex-face" and effectors[0].kind == "hemispherical_cup" and effectors[1].kind == "plate":
            rho = effectors[0].params["radius"]
            inradius = _face_inradius(vertices, pair)
            reach = rho + pair.separation + inradius
            vertex_in_cup = back_offs[0] < rho  # the vertex starts inside the cup's half-ball
            if vertex_in_cup and 0.5 * effectors[1].params["side"] >= reach:
                bound = cup_plate_caged_max(pair.separation, inradius, rho)
                if bound is not None:
                    analytic["analytic_caged_max"] = bound
        if self.kind == "edge-edge" and all(e.kind == "half_cylinder" for e in effectors):
            troughs = tuple(Trough(e.params["radius"], e.params["length"]) for e in effectors)
            bound = _edge_edge_bound(obj.shape, vertices, pair, troughs, back_offs)
            if bound is not None:
                analytic["analytic_caged_max"] = bound
        log.info(
            "%s: %s pair %d of %d, length %.6g, contact %.6g",
            path,
            self.kind,
            index,
            len(pairs),
            pair.separation,
            contact,
        )
        return PairFamily(
            object=body,
            environment=static_bodies(environment),
            contact_separation=contact,
            analytic=analytic,
            contact_frames=tuple(frames),
            effector_shapes=tuple(shapes),
            pair=pair,
            pair_index=index,
        )


def _face_inradius(vertices, pair) -> float:
    """Distance from the vertex's foot on the face to the face's boundary (radius of the disc around it in the face)."""
    from ..geometry.hull import hull_topology

    topo = hull_topology(vertices)
    foot = pair.labels[1].point
    face = set(pair.labels[1].element)
    facet = next(f for f in topo.facets if set(f.tolist()) == face)
    corners = topo.vertices[facet]
    edges = np.roll(corners, -1, axis=0) - corners
    distances = [np.linalg.norm(np.cross(e, foot - c)) / np.linalg.norm(e) for c, e in zip(corners, edges)]
    return float(min(distances))


def _edge_edge_bound(shape, vertices, pair, troughs, back_offs) -> float | None:
    """``trough_pair_caged_max`` for a pair, once both edges are known to be segments of the object."""
    import trimesh

    from ..geometry.hull import hull_topology

    topo = hull_topology(vertices)
    mesh = shape.to_trimesh()
    scale = shape.bounding_center_radius()[1]
    spans, directions = [], []
    for label in pair.labels:
        ends = topo.vertices[list(label.element)]
        direction = label.frame[:3, 0]
        along = (ends - label.point) @ direction
        samples = ends[0] + np.linspace(0.0, 1.0, 17)[:, None] * (ends[1] - ends[0])
        _, distance, _ = trimesh.proximity.closest_point(mesh, samples)
        if np.max(distance) > 1e-6 * scale:
            # a hull edge that bridges a concavity is not part of the object
            log.info("edge-edge bound: hull edge %s is not on the object's surface", label.element)
            return None
        spans.append(EdgeSpan(back=float(max(0.0, -along.min())), ahead=float(max(0.0, along.max()))))
        directions.append(direction)
    cos_angle = float(np.clip(directions[0] @ directions[1], -1.0, 1.0))
    heights = (max(0.0, back_offs[0]), max(0.0, back_offs[1]))
    return trough_pair_caged_max(pair.separation, cos_angle, tuple(spans), troughs, heights)


def _touching_offset(obj_body, frame, shape, offset, where: str = "effector") -> float:
    """Signed back-off along the frame's -z at which the effector just touches the object.

    Positive when the effector at its label penetrates the object (a cup
    whose wall cuts a blunt corner) and must back off; negative when it does
    not reach the object (a ring around a vertex) and must advance until it
    touches. Zero when it touches at the label. Accurate to 1e-6 of the
    object radius.
    """
    import fcl

    from ..world import fcl_geometries, fcl_transform

    object_pieces = [fcl.CollisionObject(g, fcl_transform(obj_body.pose)) for g in fcl_geometries(obj_body.shape)]
    effector_geometries = fcl_geometries(shape)
    request = fcl.CollisionRequest()

    def collides(back: float) -> bool:
        pose = frame @ pose_matrix([0.0, 0.0, -back]) @ offset
        for geometry in effector_geometries:
            effector = fcl.CollisionObject(geometry, fcl_transform(pose))
            for piece in object_pieces:
                if fcl.collide(effector, piece, request, fcl.CollisionResult()):
                    return True
        return False

    scale = obj_body.shape.bounding_center_radius()[1]
    resolution = 1e-6 * scale
    if collides(resolution):  # penetrates: back off to the first free offset
        far = scale
        while collides(far):
            far *= 2.0
        return bisect_transition(collides, resolution, far, resolution).fails
    if collides(-resolution):  # touches at the label
        return 0.0
    # does not reach: advance to the first contact
    advance = step_until_fails(lambda back: not collides(back), -resolution, -scale / 50.0, 2.0 * scale)
    if advance is None:
        # a ring whose hole is wider than the object there: the object passes through it
        log.warning("%s: never touches the object when advanced along its axis; left at its label", where)
        return 0.0
    return bisect_transition(collides, advance.fails, advance.holds, resolution).fails
