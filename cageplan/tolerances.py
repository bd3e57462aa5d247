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
        A start pose that touches or penetrates a body by at most
        ``contact * L`` is *in contact*, not in collision: the query lifts
        the object off by at most this much before planning, and reports
        the lift.
    margin : float
        Safety margin ``ε`` while planning: the object is inflated by
        ``margin * L``, so that certified paths keep clearance. It biases
        ``escape_min`` upwards by at most about ``2 ε`` and is reported.
    clearance_floor : float
        Certification rejects a path whose clearance to any body falls
        below ``clearance_floor * L`` somewhere along it.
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

    contact: float = 2e-3
    margin: float = 5e-4
    clearance_floor: float = 5e-5
    resolution: float = 0.25
    goal_margin: float = 0.1
    max_certify_steps: int = 200_000


DEFAULT_TOLERANCES = Tolerances()
