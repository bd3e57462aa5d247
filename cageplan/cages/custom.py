"""``type: custom``: effectors listed explicitly, each translated by ``s * direction``."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..probes import ALL_PROBES
from ..scene import Body, CageFamily, centred_object
from .base import CageParams, static_bodies


@dataclass(frozen=True)
class CustomFamily(CageFamily):
    """Effectors at their ``s = 0`` poses, moved along their directions."""

    bodies: tuple = ()

    def effectors_at(self, separation: float) -> tuple:
        effectors = []
        for spec in self.bodies:
            pose = spec.pose.copy()
            pose[:3, 3] += separation * spec.direction
            effectors.append(Body(name=spec.name, shape=spec.shape, pose=pose, soft_layer=spec.soft_layer))
        return tuple(effectors)

    def probe_kinds(self) -> tuple:
        # a custom layout may be anything, e.g. a plate under a lid that escapes only by orbiting a pin
        return ALL_PROBES

    def probe_axes(self) -> tuple:
        # each effector's direction, and the bisector of every two: the way out between them
        directions = [d / np.linalg.norm(d) for d in (spec.direction for spec in self.bodies) if np.linalg.norm(d) > 0]
        axes = list(directions)
        for i, first in enumerate(directions):
            for second in directions[i + 1 :]:
                middle = first + second
                if np.linalg.norm(middle) > 1e-9:
                    axes.append(middle / np.linalg.norm(middle))
        return tuple(axes)


@dataclass(frozen=True)
class CustomParams(CageParams):
    """A custom entry, parsed.

    Attributes
    ----------
    bodies : tuple of BodySpec
        The effectors at ``s = 0``, each with its direction.
    contact_separation : float or None
    analytic : dict of str to float
        Reference values the user states, shown beside the verdicts.
    """

    bodies: tuple = ()
    contact_separation: float | None = None
    analytic: dict = field(default_factory=dict)


class CustomCageType:
    """``type: custom``: effectors listed explicitly (a :class:`~cageplan.cages.base.CageType`)."""

    name = "custom"
    keys = ("effectors", "contact_separation", "analytic")
    required = ("effectors",)

    def parse(self, problems, path, raw) -> CustomParams | None:
        from ..schema import parse_body

        raw_effectors = raw.get("effectors")
        if not isinstance(raw_effectors, list) or not raw_effectors:
            problems.add(f"{path}.effectors", f"must be a non-empty list of bodies, got {raw_effectors!r}")
            return None
        bodies = [
            parse_body(problems, f"{path}.effectors[{i}]", b, i, moving=True) for i, b in enumerate(raw_effectors)
        ]
        contact = raw.get("contact_separation")
        if contact is not None:
            contact = problems.number(f"{path}.contact_separation", contact, nonnegative=True)
        analytic = {}
        raw_analytic = raw.get("analytic", {})
        if not isinstance(raw_analytic, dict):
            problems.add(f"{path}.analytic", f"must be a mapping of name -> number, got {raw_analytic!r}")
        else:
            for name, value in raw_analytic.items():
                number = problems.number(f"{path}.analytic.{name}", value)
                if number is not None:
                    analytic[str(name)] = number
        if any(b is None for b in bodies):
            return None
        return CustomParams(path=path, bodies=tuple(bodies), contact_separation=contact, analytic=analytic)

    def build(self, params: CustomParams, obj, object_pose, environment) -> CustomFamily:
        family = CustomFamily(
            object=centred_object(obj.name, obj.shape, object_pose),
            environment=static_bodies(environment),
            contact_separation=params.contact_separation,
            analytic=dict(params.analytic),
            bodies=params.bodies,
        )
        if any(b.soft_layer > 0 for b in params.bodies):
            from ..soft import soft_contact_max

            family = replace(family, soft_contact_max=soft_contact_max(family, start=params.contact_separation or 0.0))
        return family


class SoftCageType(CustomCageType):
    """``type: soft``: a custom cage whose effectors must include soft layers (caging-based grasping)."""

    name = "soft"

    def parse(self, problems, path, raw) -> CustomParams | None:
        effectors = raw.get("effectors")
        if isinstance(effectors, list) and not any(isinstance(e, dict) and e.get("soft_layer") for e in effectors):
            problems.add(f"{path}.effectors", "a soft cage needs at least one effector with soft_layer > 0, got none")
            return None
        return super().parse(problems, path, raw)
