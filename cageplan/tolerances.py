"""The one place where numerical tolerances live.

Lengths are relative to the object's bounding radius ``L`` unless stated, so
the same defaults work for a 5 mm nut in metres and a 200 mm pair of
scissors in millimetres.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Tolerances:
    """Tolerances of one escape query, as fractions of the object radius ``L``.

    Attributes
    ----------
    contact : float
        Contact tolerance ``δ``: bodies may touch and overlap by up to
        ``contact * L``. Geometry is checked as the object *eroded* by ``δ``,
        so an object resting on a table or squeezed between two effectors
        is a valid start. Escapes are certified for the eroded object: they
        may pass gaps up to ``2 δ`` narrower than the object (reported).
    margin : float
        Planning margin ``ε < δ``: the planner checks the object eroded by
        only ``δ - ε``, so that its paths keep about ``ε`` of clearance when
        certified. Paths the planner finds therefore need gaps about
        ``2 (δ - ε)`` narrower than the object.
    clearance_floor : float
        Certification rejects a path whose eroded object comes closer than
        ``clearance_floor * L`` to any body somewhere along it.
    resolution : float
        Default motion-checking resolution, as a fraction of the thinnest
        feature of the scene (not of ``L``).
    goal_margin : float
        How far beyond "touching the effectors' bounding sphere" the goal
        sphere lies, as a fraction of ``L``.
    max_certify_steps : int
        Conservative-advancement steps allowed for one path before it is
        reported as uncertified.
    """

    contact: float = 1e-3
    margin: float = 5e-4
    clearance_floor: float = 5e-5
    resolution: float = 0.25
    goal_margin: float = 0.1
    max_certify_steps: int = 200_000


DEFAULT_TOLERANCES = Tolerances()
