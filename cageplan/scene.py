"""Scenes: numpy-only descriptions of one escape query's bodies.

A Scene knows nothing of FCL or OMPL. The object is stored in a *centred*
frame (origin at the centre of its bounds), so that the planner rotates it
about its middle and ``radius`` bounds every point's distance to the origin.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from .geometry.shapes import Shape
from .geometry.transforms import pose_matrix
from .probes import DEFAULT_PROBES


@dataclass(frozen=True)
class Body:
    """A shape at a pose.

    Attributes
    ----------
    name : str
    shape : Shape
        The rigid part.
    pose : (4, 4) float
    soft_layer : float
        Thickness of a soft layer around the rigid part (caging-based
        grasping, :mod:`cageplan.soft`). Collision checks and escape queries
        see only the rigid part: a soft layer gives way, so a cage must not
        rely on it.
    """

    name: str
    shape: Shape
    pose: np.ndarray
    soft_layer: float = 0.0

    def bounding_sphere(self) -> tuple[np.ndarray, float]:
        """World centre and radius of a sphere containing the body."""
        center, radius = self.shape.bounding_center_radius()
        return self.pose[:3, :3] @ center + self.pose[:3, 3], radius


@dataclass(frozen=True)
class Scene:
    """Everything one escape query needs, as plain geometry.

    Attributes
    ----------
    object : Body
        The moving body, in its centred frame, at its start pose.
    effectors : tuple of Body
    environment : tuple of Body
    separation : float
    probe_axes : tuple of (3,) float
        The cage's own directions (a pair's normal, the effectors' axes) that
        the escape probes try besides the world axes.
    probe_kinds : tuple of ProbeKind
        The probe families worth trying (:mod:`cageplan.probes`).
    """

    object: Body
    effectors: tuple
    environment: tuple = ()
    separation: float = 0.0
    probe_axes: tuple = ()
    probe_kinds: tuple = DEFAULT_PROBES

    @property
    def obstacles(self) -> tuple:
        return tuple(self.effectors) + tuple(self.environment)

    @property
    def object_radius(self) -> float:
        return self.object.shape.bounding_center_radius()[1]

    def thinnest_feature(self) -> float:
        """The thinnest feature among the object and the effectors (the environment is usually huge)."""
        bodies = [self.object] + list(self.effectors or self.environment)
        return min(body.shape.thinnest_feature() for body in bodies)

    def effector_sphere(self) -> tuple[np.ndarray, float]:
        """Centre and radius of a sphere containing every effector.

        The object escapes once its centre is an object radius (plus a
        margin) beyond this sphere: it can then touch no effector. A start
        already out there escapes with no motion (:class:`~cageplan.query.Finder`
        ``START``); the sphere is not grown to contain it, which would make
        an object placed far away look caged by the distance alone.

        Returns
        -------
        center : (3,) float
        radius : float
        """
        spheres = [body.bounding_sphere() for body in self.effectors] or [self.object.bounding_sphere()]
        centers = np.array([c for c, _ in spheres])
        center = centers.mean(axis=0)
        radius = max(float(np.linalg.norm(c - center)) + r for c, r in spheres)
        return center, radius


def centred_object(name: str, shape: Shape, pose: np.ndarray) -> Body:
    """The object as a Body in its centred frame.

    Parameters
    ----------
    shape : Shape
        In the object's own frame.
    pose : (4, 4) float
        The object's pose (of its own frame).
    """
    center, _ = shape.bounding_center_radius()
    if shape.is_primitive or not np.any(center):
        return Body(name=name, shape=shape, pose=np.array(pose, dtype=np.float64))
    return Body(name=name, shape=shape.translated(center), pose=pose @ pose_matrix(center))


@dataclass(frozen=True)
class CageFamily:
    """Base of every cage builder's result: ``s -> Scene``.

    Attributes
    ----------
    object : Body
        Centred object at its start pose.
    environment : tuple of Body
    contact_separation : float or None
        Separation at which the effectors touch the object, where known.
    analytic : dict
        Analytic reference values (e.g. ``analytic_caged_max``) for reports.
    soft_contact_max : float or None
        With soft-layered effectors: the largest separation at which every
        soft layer still presses on the object at its start pose.
    """

    object: Body
    environment: tuple
    contact_separation: float | None = None
    analytic: dict = field(default_factory=dict)
    soft_contact_max: float | None = None

    def effectors_at(self, separation: float) -> tuple:
        raise NotImplementedError

    def references(self) -> dict:
        """What the reports show beside the verdicts: ``analytic``, plus what is measured only when asked for.

        A hand's or jaws' position margin runs escape queries, so it is measured here, once, when a summary
        asks, not when the config is built (:mod:`cageplan.cages.margin`).
        """
        return {**self.analytic, **self.measured}

    @functools.cached_property
    def measured(self) -> dict:
        """References measured on demand (none by default); cached on the family."""
        return {}

    def probe_axes(self) -> tuple:
        """Directions of the cage worth probing for straight escapes (none beyond the world axes by default)."""
        return ()

    def probe_kinds(self) -> tuple:
        """The probe families worth trying for this cage type (:data:`cageplan.probes.DEFAULT_PROBES`)."""
        return DEFAULT_PROBES

    def row_fields(self, separation: float) -> dict:
        """Values this cage type adds to every row at ``separation`` (fields of :class:`~cageplan.rows.QueryRow`)."""
        return {}

    def separation_range(self) -> tuple | None:
        """``(low, high)``: the separations the effectors can reach, or ``None`` when any is reachable."""
        return None

    def scene(self, separation: float) -> Scene:
        return Scene(
            object=self.object,
            effectors=self.effectors_at(separation),
            environment=self.environment,
            separation=float(separation),
            probe_axes=self.probe_axes(),
            probe_kinds=self.probe_kinds(),
        )
