"""The position margin of caging-based grasps: how far each effector may be off and still cage and hold.

Maeda et al. claim that caging-based grasping tolerates sensing and control
error; ``position_margin`` measures it. It is the largest per-effector
displacement ``e`` such that every sampled perturbation within ``e`` keeps the
rigid cage and the soft hold. The same unit perturbations are scaled at every
``e``, the margin is bracketed by doubling steps from ``MARGIN_FIRST_STEP``
scales and bisected to ``MARGIN_TOLERANCE`` scales (:func:`search_margin`,
shared by every cage type). It assumes that a larger error does not help.

Two judges use it:

- planar robots (:func:`cageplan.cages.robots.sampled_position_margin`): the
  exact planar oracle judges each draw;
- hands and jaws in 3D (:func:`sampled_position_margin_3d`): each effector
  group (a jaw, or a finger: the links sharing a name up to the first ``_``)
  moves rigidly by ``e`` times a point drawn uniformly in the unit ball. A
  draw keeps the hold when every group's soft part still presses on the
  object at its start (the criterion of ``soft_contact_max``), and keeps the
  cage when an escape query with ``checks`` validity checks finds no
  certified escape. The second is evidence within a budget, like
  ``caged_max``; the worst draw at the margin is queried again with
  ``VERIFY_FACTOR`` times the budget (``position_margin_verified``).

In both, the formation is placed where every rigid part is at least ``e``
clear of the object's start (:func:`clear_separation`), so that no error of
``e`` pushes a rigid part into it. Where a sufficient condition bounds a gap,
the analytic margin is half its slack: moving each effector by at most ``e``
changes every gap by at most ``2 e``.
"""

from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..bisection import bisect_transition, step_until_fails
from ..errors import GeometryError
from ..scene import Body, Scene
from .contact import ObjectProbe, group_compressions, group_of

log = logging.getLogger(__name__)

#: Keys of ``margin:``; ``checks`` only where escape queries judge the draws (hands, jaws).
MARGIN_KEYS = ("samples", "seed")
QUERY_MARGIN_KEYS = MARGIN_KEYS + ("checks",)
#: Default and largest number of sampled perturbations.
MARGIN_SAMPLES, MARGIN_SAMPLES_MAX = 16, 256
#: Default validity checks of each escape query that judges a 3D draw.
MARGIN_CHECKS = 4000
#: The worst draw at the margin is queried again with this many times the budget.
VERIFY_FACTOR = 4
#: Seconds cap of each escape query that judges a draw (its budget is its checks; the cap only stops a stall).
QUERY_TIME_LIMIT = 60.0
#: The search, in scales: first step (then doubling), largest margin looked for, bisection tolerance.
MARGIN_FIRST_STEP, MARGIN_LIMIT, MARGIN_TOLERANCE = 1.0 / 32.0, 1.0, 1.0 / 256.0


class DrawOutcome(enum.Enum):
    """What one perturbed draw did at one error."""

    HELD = "held"  #: it keeps the cage and the hold
    LOOSE = "loose"  #: a soft part no longer holds the object
    ESCAPES = "escapes"  #: the rigid parts no longer cage it (a certified escape, or the planar oracle's proof)
    UNDECIDED = "undecided"  #: the planar oracle could not tell (counts against)
    UNREACHABLE = "unreachable"  #: no formation within reach keeps every rigid part that far clear
    NOT_VERIFIED = "not_verified"  #: an escape query ended otherwise (an invalid start, an uncertified path)
    CONDITION = "condition"  #: a sufficient condition's slack is used up (the analytic margin)


@dataclass(frozen=True)
class MarginSpec:
    """A ``margin: {samples, seed, checks}`` entry, parsed."""

    samples: int = MARGIN_SAMPLES
    seed: int = 1
    checks: int = MARGIN_CHECKS


def parse_margin(problems, path: str, raw, keys: tuple = MARGIN_KEYS) -> MarginSpec | None:
    """``margin: {samples, seed[, checks]}`` -> :class:`MarginSpec`, or ``None`` (a problem was added)."""
    spec = problems.mapping(path, raw if raw is not None else {}, keys)
    if spec is None:
        return None
    samples, seed, checks = spec.get("samples", MARGIN_SAMPLES), spec.get("seed", 1), spec.get("checks", MARGIN_CHECKS)
    ok = True
    if not (_whole(samples) and 1 <= samples <= MARGIN_SAMPLES_MAX):
        problems.add(f"{path}.samples", f"must be a whole number from 1 to {MARGIN_SAMPLES_MAX}, got {samples!r}")
        ok = False
    if not (_whole(seed) and seed >= 0):
        problems.add(f"{path}.seed", f"must be a whole number >= 0, got {seed!r}")
        ok = False
    if not (_whole(checks) and checks >= 100):
        problems.add(f"{path}.checks", f"must be a whole number >= 100 (validity checks per query), got {checks!r}")
        ok = False
    return MarginSpec(samples, seed, checks) if ok else None


def _whole(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


@dataclass(frozen=True)
class PositionMargin:
    """A sampled position margin.

    Attributes
    ----------
    margin : float or None
        The largest ``e`` found for which every sample keeps the cage (and the hold); ``None`` when a sample
        fails already at ``MARGIN_TOLERANCE`` scales; the search's limit when nothing failed up to there
        (``MARGIN_LIMIT`` scales in the plane, the object's bounding radius in 3D).
    samples : int
        Perturbations sampled (the same unit perturbations at every ``e``).
    directions : (samples, n, 2) or (samples, n, 3) float
        The unit-disc (planar) or unit-ball (3D) perturbations: effector ``i`` of sample ``k`` moves by
        ``e * directions[k, i]``.
    failing : float or None
        The smallest ``e`` at which a sample failed (the bisection's other end).
    worst : int or None
        The first sample that failed there: the worst sampled perturbation.
    verdict : DrawOutcome or None
        Why the worst draw failed there (``None`` when none failed).
    verified : bool or None
        3D: whether the worst draw at the margin also kept the cage against ``VERIFY_FACTOR`` times the budget
        (``None``: not queried).
    """

    margin: float | None
    samples: int
    directions: np.ndarray
    failing: float | None = None
    worst: int | None = None
    verdict: DrawOutcome | None = None
    verified: bool | None = None


def unit_draws(samples: int, count: int, seed: int, dimension: int) -> np.ndarray:
    """Points uniform in the unit disc (``dimension`` 2) or ball (3), ``(samples, count, dimension)`` float."""
    rng = np.random.default_rng(seed)
    if dimension == 2:
        angles = rng.uniform(0.0, 2.0 * math.pi, size=(samples, count))
        radii = np.sqrt(rng.random((samples, count)))
        return np.stack([radii * np.cos(angles), radii * np.sin(angles)], axis=-1)
    normal = rng.normal(size=(samples, count, 3))
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return normal * np.cbrt(rng.random((samples, count, 1)))


def search_margin(
    judge: Callable[[float, int], DrawOutcome],
    samples: int,
    directions: np.ndarray,
    scale: float,
    limit: float | None = None,
):
    """Bracket and bisect the largest ``e`` at which ``judge(e, k)`` is ``HELD`` for every sample ``k``.

    Parameters
    ----------
    judge : callable (e, k) -> DrawOutcome
        ``HELD``, or why sample ``k`` fails at error ``e``.
    samples : int
    directions : ndarray
        Kept in the result.
    scale : float
        The length the search's steps are fractions of (a rigid radius).
    limit : float, optional
        The largest margin looked for (default ``MARGIN_LIMIT * scale``).

    Returns
    -------
    margin : PositionMargin
    """
    record = {}

    def keeps(e: float) -> bool:
        for k in range(samples):
            outcome = judge(e, k)
            if outcome is not DrawOutcome.HELD:
                record[e] = (k, outcome)
                return False
        return True

    smallest = MARGIN_TOLERANCE * scale  # at e = 0 the effectors may touch the object, which no judge can use
    if not keeps(smallest):
        k, outcome = record[smallest]
        return PositionMargin(None, samples, directions, smallest, k, outcome)
    limit = MARGIN_LIMIT * scale if limit is None else limit
    bracket = step_until_fails(keeps, smallest, MARGIN_FIRST_STEP * scale, limit, growth=2.0)
    if bracket is None:
        return PositionMargin(limit, samples, directions)
    found = bisect_transition(keeps, bracket.holds, bracket.fails, MARGIN_TOLERANCE * scale)
    worst, outcome = record[found.fails]
    log.debug(
        "position margin %.6g (%d samples), sample %d %s at %.6g", found.holds, samples, worst, outcome, found.fails
    )
    return PositionMargin(found.holds, samples, directions, found.fails, worst, outcome)


def clear_separation(
    clearance: Callable[[float], float], base: float, e: float, limit: float, tolerance: float
) -> float | None:
    """The smallest separation from ``base`` at which every rigid part is at least ``e`` clear of the object.

    Parameters
    ----------
    clearance : callable float -> float
        The rigid parts' smallest distance to the object's start at a separation (it grows with the separation).
    base : float
        Where the search starts (the contact separation, or the closest the effectors reach).
    e : float
    limit : float
        The largest separation to look at.
    tolerance : float
        Of the bisection.

    Returns
    -------
    separation : float or None
        The clear end of the bisected bracket; ``None`` when not even ``limit`` is clear enough.
    """

    def short(separation: float) -> bool:
        return clearance(separation) < e

    if e <= 0.0 or not short(base):
        return base
    if short(limit):
        return None
    bracket = step_until_fails(short, base, e, limit - base, growth=2.0)
    holds, fails = (base, limit) if bracket is None else (bracket.holds, bracket.fails)  # a doubling passed the limit
    return bisect_transition(short, holds, fails, tolerance).fails


def effector_groups(links) -> dict:
    """Link indices by group: a jaw or finger is the links sharing a name up to the first ``_`` (``jaw1_post``)."""
    groups: dict[str, list] = {}
    for index, link in enumerate(links):
        groups.setdefault(group_of(link.name), []).append(index)
    return groups


def moved_links(links, groups: dict, shifts: np.ndarray) -> tuple:
    """The links with group ``g`` (in ``groups`` order) translated by ``shifts[g]`` ((n, 3) float)."""
    moved = list(links)
    for shift, indices in zip(np.asarray(shifts, dtype=np.float64), groups.values()):
        for i in indices:
            link = links[i]
            pose = link.pose.copy()
            pose[:3, 3] += shift
            moved[i] = Body(link.name, link.shape, pose, soft_layer=link.soft_layer)
    return tuple(moved)


@dataclass
class MarginScenes:
    """Where a 3D family's margin puts its effectors (:func:`sampled_position_margin_3d`)."""

    family: object
    directions: np.ndarray
    base: float
    limit: float
    probe: object
    placements: dict = field(default_factory=dict)  #: e -> separation, shared by every draw at that error

    def separation(self, e: float) -> float | None:
        """:func:`clear_separation` of the family's rigid links for error ``e``."""

        def clearance(separation: float) -> float:
            return min(self.probe.distance(link) for link in self.family.links_at(separation))

        if e not in self.placements:
            self.placements[e] = clear_separation(clearance, self.base, e, self.limit, 1e-9 * self.limit)
        return self.placements[e]

    def links(self, e: float, k: int, separation: float) -> tuple:
        """Draw ``k``'s links at ``separation``, each group moved by ``e * directions[k, group]``."""
        links = self.family.links_at(separation)
        return moved_links(links, effector_groups(links), e * self.directions[k])

    def scene(self, e: float, k: int) -> Scene:
        """Draw ``k`` at error ``e``, for an escape query (the palm, if any, stays where it is)."""
        family = self.family
        separation = self.separation(e)
        if separation is None:
            raise GeometryError(f"no separation up to {self.limit:.6g} keeps every rigid link {e:.6g} clear")
        links = self.links(e, k, separation)
        others = tuple(family.effectors_at(separation)[len(links) :])
        return Scene(
            family.object,
            links + others,
            family.environment,
            separation,
            probe_axes=family.probe_axes(),
            probe_kinds=family.probe_kinds(),
        )


def margin_scenes(family, spec: MarginSpec) -> MarginScenes:
    """The 3D draws of a hand or jaws family: one unit-ball shift per effector group."""
    reach = family.separation_range()
    if family.contact_separation is not None:
        base = family.contact_separation
    else:
        base = reach[0] if reach is not None else 0.0
    count = len(effector_groups(family.links_at(base)))
    limit = reach[1] if reach is not None else base + 4.0 * family.object.shape.bounding_center_radius()[1]
    return MarginScenes(family, unit_draws(spec.samples, count, spec.seed, 3), base, limit, ObjectProbe(family.object))


def sampled_position_margin_3d(family, spec: MarginSpec, draws: MarginScenes | None = None) -> PositionMargin:
    """The position margin of a hand or jaws cage, each draw judged by its soft contact and an escape query.

    Parameters
    ----------
    family : CageFamily
        With ``links_at(s)``, ``soft_layer`` and ``separation_range()`` (a hand, the jaws).
    spec : MarginSpec
    draws : MarginScenes, optional
        The family's draws (:func:`margin_scenes`), to share with the analytic margin.

    Returns
    -------
    margin : PositionMargin
        With ``directions`` of shape ``(samples, groups, 3)`` and the worst draw's verification.
    """
    from ..query import QuerySettings, run_query
    from ..rows import Verdict

    draws = margin_scenes(family, spec) if draws is None else draws
    scale = margin_scale(family, draws.base)
    log.info(
        "%s: sampling the position margin (%d draws, escape queries of %d checks)",
        family.object.name,
        spec.samples,
        spec.checks,
    )
    soft = family.soft_layer > 0

    def query(e: float, k: int, checks: int) -> DrawOutcome:
        settings = QuerySettings(max_checks=checks, time_limit=QUERY_TIME_LIMIT, seed=spec.seed + k)
        result = run_query(draws.scene(e, k), settings)
        if result.verdict is Verdict.ESCAPED:
            return DrawOutcome.ESCAPES
        return DrawOutcome.HELD if result.verdict is Verdict.NO_ESCAPE_FOUND else DrawOutcome.NOT_VERIFIED

    def judge(e: float, k: int) -> DrawOutcome:
        separation = draws.separation(e)
        if separation is None:
            return DrawOutcome.UNREACHABLE  # the effectors cannot back off far enough to tolerate e
        if soft:
            pressed = group_compressions(draws.links(e, k, separation), draws.probe)
            if min(pressed.values()) <= 0.0:
                return DrawOutcome.LOOSE
        return query(e, k, spec.checks)

    result = search_margin(judge, spec.samples, draws.directions, scale, margin_limit(family))
    if result.margin is None:
        return result
    worst = 0 if result.worst is None else result.worst
    verified = query(result.margin, worst, VERIFY_FACTOR * spec.checks) is DrawOutcome.HELD
    if not verified:
        log.warning(
            "position margin %.6g: draw %d escapes with %d checks at the margin",
            result.margin,
            worst,
            VERIFY_FACTOR * spec.checks,
        )
    return PositionMargin(
        result.margin,
        result.samples,
        result.directions,
        result.failing,
        result.worst,
        result.verdict,
        verified,
    )


def margin_fields(result: PositionMargin, key: str = "position_margin") -> dict:
    """What a summary reports of a sampled margin (``analytic`` entries)."""
    fields = {key: result.margin, "position_margin_samples": result.samples}
    if result.verdict is not None:
        fields["position_margin_fails_by"] = result.verdict.value
        fields["position_margin_fails_at"] = result.failing
        fields["position_margin_worst_draw"] = result.worst
    if result.verified is not None:
        fields["position_margin_verified"] = result.verified
    return fields


def analytic_margin(slack: Callable[[float], float], draws: MarginScenes, scale: float) -> float | None:
    """The analytic margin: the largest ``e`` with ``slack(s) > 2 e`` where the formation is placed for ``e``.

    Parameters
    ----------
    slack : callable float -> float
        How much the sufficient conditions' gaps may still grow at a separation (the smallest over the
        conditions; negative: one fails).
    draws : MarginScenes
        Where the formation is placed for an error (:meth:`MarginScenes.separation`).
    scale : float
        Of the search (:func:`search_margin`).

    Returns
    -------
    margin : float or None
        ``None`` when the conditions fail already at the smallest error.
    """

    def judge(e: float, _k: int) -> DrawOutcome:
        separation = draws.separation(e)
        return DrawOutcome.HELD if separation is not None and slack(separation) > 2.0 * e else DrawOutcome.CONDITION

    return search_margin(judge, 1, np.zeros((1, 0, 3)), scale, margin_limit(draws.family)).margin


def position_margin_fields(family, spec: MarginSpec, slack: Callable[[float], float] | None = None) -> dict:
    """A hand's or jaws' ``analytic`` entries of the margin: sampled (and verified), and analytic where ``slack``.

    Returns
    -------
    fields : dict
        ``position_margin``, ``position_margin_samples``, ``position_margin_fails_by``,
        ``position_margin_fails_at`` and ``position_margin_worst_draw`` (when a draw failed),
        ``position_margin_verified`` and, with ``slack``, ``position_margin_analytic``.
    """
    draws = margin_scenes(family, spec)  # one object probe and one placement cache for both margins
    result = sampled_position_margin_3d(family, spec, draws)
    fields = margin_fields(result)
    if slack is not None:
        fields["position_margin_analytic"] = analytic_margin(slack, draws, margin_scale(family, draws.base))
    return fields


def margin_limit(family) -> float:
    """The largest 3D margin looked for: the object's bounding radius (no grasp tolerates an error beyond it)."""
    return float(family.object.shape.bounding_center_radius()[1])


def margin_scale(family, separation: float) -> float:
    """The search's length scale: the soft layer, or half the thinnest rigid link."""
    return max(family.soft_layer, 0.5 * min(link.shape.thinnest_feature() for link in family.links_at(separation)))


def measured_margin(family) -> dict:
    """A hand's or jaws' ``measured`` references: :func:`position_margin_fields` of its ``margin_spec``, if any."""
    if family.margin_spec is None:
        return {}
    return position_margin_fields(family, family.margin_spec, family.margin_slack)
