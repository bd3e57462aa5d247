"""One certified escape query: Scene -> CollisionWorld -> plan -> certify -> EscapeResult."""

from __future__ import annotations

import enum
import logging
import time
from dataclasses import dataclass, field

import numpy as np

from .certify import certify_path
from .geometry.transforms import matrix_to_quat
from .planners import DEFAULT_PORTFOLIO, DEFAULT_PROBES, DEFAULT_SEED, DEFAULT_TIME_LIMIT
from .planning import EscapeProblem, PlanStatus, plan_escape
from .probes import run_probes
from .scene import Scene
from .shortcut import path_length, shortcut_path
from .slab import PLANAR_PLANNER, measure_slab, plan_planar_escape
from .tolerances import DEFAULT_TOLERANCES, Tolerances
from .world import CollisionWorld

log = logging.getLogger(__name__)

#: Times a query refines its resolution after a path fails certification.
MAX_REFINEMENTS = 3
#: Resolution divisor per refinement.
REFINE_FACTOR = 4.0
#: Share of the planning budget the planar planner gets when the start is in a thin slab; SE(3) planning keeps
#: the rest, since the object may still escape by tilting.
SLAB_SHARE = 0.5


class Verdict(enum.Enum):
    """The answer of one escape query."""

    ESCAPED = "escaped"  #: a certified escape path exists
    NO_ESCAPE_FOUND = "no_escape_found"  #: the budget was used up; evidence, not proof
    UNCERTIFIED = "uncertified"  #: planner paths were found but none passed certification
    INVALID_START = "invalid_start"  #: the object penetrates a body at the start
    PROVEN = "proven"  #: a sound over-approximation of the free space shows no escape path (no planner ran)


class Space(enum.Enum):
    """Where the object moves."""

    SE3 = "se3"  #: rigid motions in space
    PLANAR = "planar"  #: x, y and yaw in the plane of the table (``space: planar``), planned in SE(2)


@dataclass(frozen=True)
class QuerySettings:
    """Budget and tolerances of one query, in scene units (``None``: derived from the scene).

    The defaults are those of the first trial that ``verify`` runs at a
    separation (:mod:`cageplan.planners` holds them for both).

    Attributes
    ----------
    planner : str
    time_limit : float
        Planning seconds in total, refinements included.
    max_checks : int or None
        Validity checks in total, refinements included (a budget that does not
        depend on the machine's load); ``None`` for the time limit alone.
    seed : int
    resolution, contact, margin, clearance_floor : float or None
    probes : bool
        Try the straight-line escape probes before planning.
    space : Space
        ``Space.PLANAR`` plans in SE(2) only (probes slide and turn in the plane); the path is certified in SE(3).
    """

    planner: str = DEFAULT_PORTFOLIO[0]
    time_limit: float = DEFAULT_TIME_LIMIT
    max_checks: int | None = None
    seed: int = DEFAULT_SEED
    resolution: float | None = None
    contact: float | None = None
    margin: float | None = None
    clearance_floor: float | None = None
    probes: bool = DEFAULT_PROBES
    space: Space = Space.SE3


class Finder(enum.Enum):
    """What found a certified escape."""

    PLANNER = "planner"
    PROBE = "probe"
    START = "start"  #: the (valid) start already lies in the far region: nothing holds the object
    SLAB = "slab"  #: the planar (x, y, yaw) planner in a thin slab of free space, certified in SE(3)


@dataclass(frozen=True)
class EscapeResult:
    """Everything one query reports.

    Attributes
    ----------
    verdict : Verdict
    time_s : float
        Wall time of the query (start check, planning and certification).
    found_by : Finder or None
        What found the certified escape (``None`` unless ``ESCAPED``).
    plan_time_s : float
        Time inside the planners; bounded by the time limit.
    probe_time_s : float
        Time spent on the escape probes (outside the planning budget).
    certify_time_s : float
        Time spent certifying paths (on top of the planning budget).
    states_checked : int
        Validity checks made by the planner(s).
    planner : str
    seed : int
    attempts : int
        Planner runs (1 + refinements after failed certifications).
    tunnels_caught : int
        Planner paths that certification rejected.
    resolution : float
        The final motion-checking resolution (length).
    margin, contact_tolerance, clearance_floor : float
        Tolerances used, in scene units.
    invalid_pairs : tuple of str
        For ``INVALID_START``: the bodies the object penetrates or is enclosed by.
    path : (n, 7) float
        The certified path (empty otherwise): a planner's path after its shortcuts (:mod:`cageplan.shortcut`).
    planned_path_length : float
        Translational length of the path as the planner or probe found it, before shortcuts (nan: no path).
    certify_steps : int
        States measured to certify the reported path.
    probe_checks : int
        Validity checks spent by the probes (included in ``states_checked``).
    min_clearance : float
        Smallest clearance along the certified path (nan otherwise).
    message : str
    slab : Slab or None
        The z, roll and pitch ranges measured at the start (:mod:`cageplan.slab`), when planning ran.
    """

    verdict: Verdict
    time_s: float
    states_checked: int
    planner: str
    seed: int
    found_by: Finder | None = None
    plan_time_s: float = 0.0
    probe_time_s: float = 0.0
    certify_time_s: float = 0.0
    attempts: int = 0
    tunnels_caught: int = 0
    resolution: float = float("nan")
    margin: float = 0.0
    contact_tolerance: float = 0.0
    clearance_floor: float = 0.0
    invalid_pairs: tuple = ()
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)), repr=False)
    planned_path_length: float = float("nan")
    certify_steps: int = 0
    probe_checks: int = 0
    min_clearance: float = float("nan")
    message: str = ""
    slab: object = None

    @property
    def path_length(self) -> float:
        """Translational length of the certified path."""
        return path_length(self.path)


@dataclass(frozen=True)
class StartCheck:
    """Whether the start pose is usable.

    Attributes
    ----------
    ok : bool
    position : (3,) float
    quat : (4,) float
    pairs : tuple of str
        Bodies penetrated (deeper than the contact tolerance) or enclosing
        the object, when not ``ok``.
    message : str
    """

    ok: bool
    position: np.ndarray
    quat: np.ndarray
    pairs: tuple = ()
    message: str = ""


def check_start(world: CollisionWorld, object_name: str) -> StartCheck:
    """Check the object's start pose in ``world``.

    Touching is not penetrating: contact within the world's tolerance ``δ``
    is a valid start. A deeper penetration, or an enclosure (mesh inside
    mesh, which FCL surfaces cannot see), is reported with the bodies.
    """
    pose = world.scene.object.pose
    position, quat = pose[:3, 3].copy(), matrix_to_quat(pose[:3, :3])
    enclosed = world.contained_in(position, quat)
    if not enclosed and world.is_free(position, quat):
        return StartCheck(True, position, quat)
    pairs = tuple(enclosed) or tuple(world.colliding(position, quat)) or tuple(world.colliding(position, quat, True))
    if enclosed:
        message = f"object {object_name!r} is enclosed by " + ", ".join(repr(p) for p in pairs) + " at the start pose"
    else:
        message = (
            f"object {object_name!r} penetrates "
            + ", ".join(repr(p) for p in pairs)
            + f" at the start pose (deeper than the contact tolerance {world.contact:.3g})"
        )
    return StartCheck(False, position, quat, pairs, message)


def resolve_tolerances(scene: Scene, settings: QuerySettings, tolerances: Tolerances = DEFAULT_TOLERANCES) -> dict:
    """Absolute margin, contact tolerance, clearance floor and resolution of a query."""
    L = scene.object_radius
    margin = settings.margin if settings.margin is not None else tolerances.margin * L
    contact = settings.contact if settings.contact is not None else tolerances.contact * L
    floor = settings.clearance_floor if settings.clearance_floor is not None else tolerances.clearance_floor * L
    floor = min(floor, 0.5 * margin) if margin > 0 else floor
    if margin >= contact > 0:
        margin = 0.5 * contact  # a touching start must stay valid for the planner
    resolution = settings.resolution or tolerances.resolution * scene.thinnest_feature()
    return dict(margin=margin, contact_tolerance=contact, clearance_floor=floor, resolution=resolution)


def _slab_text(slab, length_scale: float) -> str:
    return (
        f"z range {slab.z:.3g} = {slab.z / length_scale:.2g} L, roll {np.degrees(slab.roll):.2g} deg, "
        f"pitch {np.degrees(slab.pitch):.2g} deg"
    )


def run_query(scene: Scene, settings: QuerySettings, tolerances: Tolerances = DEFAULT_TOLERANCES) -> EscapeResult:
    """Ask whether the object can escape the scene, with a certified answer.

    Parameters
    ----------
    scene : Scene
    settings : QuerySettings
    tolerances : Tolerances
        Relative defaults for whatever ``settings`` leaves ``None``.

    Returns
    -------
    result : EscapeResult
    """
    began = time.perf_counter()
    planar = settings.space is Space.PLANAR
    L = scene.object_radius
    common = dict(planner=settings.planner, seed=settings.seed, **resolve_tolerances(scene, settings, tolerances))
    margin, contact = common["margin"], common["contact_tolerance"]
    floor, resolution = common["clearance_floor"], common["resolution"]
    world = CollisionWorld(scene, contact=contact, margin=margin)

    # -- start validity: penetration, containment, contact ------------------
    start = check_start(world, scene.object.name)
    if not start.ok:
        return EscapeResult(
            Verdict.INVALID_START,
            time.perf_counter() - began,
            world.checks,
            invalid_pairs=start.pairs,
            message=start.message,
            **common,
        )

    # -- plan, certify, refine ----------------------------------------------
    separations = world.separations().remembering(start.position, start.quat)
    start_clearance = float(separations.smallest(start.position, start.quat))
    if 0.0 < start_clearance < 2.0 * floor:
        # A start that rests on a body keeps only the clearance its erosion gives there (kappa * delta, as little as
        # 0.05 delta at a sharp blade): a floor above that would reject every path at its first state. The floor only
        # bounds the work of conservative advancement; any positive clearance keeps it sound.
        floor = 0.5 * start_clearance
        common["clearance_floor"] = floor
    center, effector_radius = scene.effector_sphere()
    goal_radius = effector_radius + L * (1.0 + tolerances.goal_margin)
    rng = np.random.default_rng(settings.seed)
    checks, attempts, tunnels = 0, 0, 0
    plan_time = certify_time = 0.0
    start_state = np.concatenate([start.position, start.quat])
    reach = float(np.linalg.norm(start.position - center))
    if reach >= goal_radius:
        # The escape region is "beyond the effectors' sphere": a valid start out there escapes with no motion.
        # Planning from it would be wrong both ways (OMPL's bounds exclude it; probes measure from inside).
        return EscapeResult(
            Verdict.ESCAPED,
            time.perf_counter() - began,
            world.checks,
            found_by=Finder.START,
            path=start_state[None, :],
            min_clearance=float(world.clearance(start.position, start.quat)),
            message=f"the start is already outside the cage: {reach:.6g} from the effectors' centre, "
            f"beyond the far region's radius {goal_radius:.6g}",
            **common,
        )
    probe_time = 0.0
    if settings.probes:
        probe_began = time.perf_counter()
        probe = run_probes(
            world.is_free,
            world.clearance,
            start_state,
            scene.probe_axes,
            center,
            goal_radius,
            L,
            resolution,
            floor,
            tolerances.max_certify_steps,
            pivots=[body.pose[:3, 3] for body in scene.effectors],
            planar=planar,
            separations=separations,
            kinds=scene.probe_kinds,
        )
        probe_time = time.perf_counter() - probe_began
        if probe.escaped:
            return EscapeResult(
                Verdict.ESCAPED,
                time.perf_counter() - began,
                probe.checks,
                found_by=Finder.PROBE,
                probe_time_s=probe_time,
                probe_checks=probe.checks,
                path=probe.path,
                planned_path_length=path_length(probe.path),
                certify_steps=probe.certify_steps,
                min_clearance=probe.min_clearance,
                message=f"{probe.description}; certified in {probe.certify_steps} clearance steps",
                **common,
            )
        checks += probe.checks
    probe_checks = checks  # the planners' budget counts their own checks only

    def certified_escape(outcome, finder: Finder, words: str) -> EscapeResult | None:
        """The escape result if ``outcome``'s path, shortcut or as planned, passes certification.

        Otherwise count a caught tunnel.
        """
        nonlocal certify_time, tunnels, checks
        certify_began = time.perf_counter()
        shortcut = shortcut_path(outcome.path, world.is_free, L, resolution, center, goal_radius)
        checks += shortcut.checks

        def candidates():
            """The coarse shortcut, then one checked at the planning resolution, then the planner's own path."""
            nonlocal checks
            yield shortcut.path
            fine = shortcut_path(outcome.path, world.is_free, L, resolution, center, goal_radius, coarsening=1.0)
            checks += fine.checks
            if not np.array_equal(fine.path, shortcut.path):
                yield fine.path
            if not (np.array_equal(outcome.path, shortcut.path) or np.array_equal(outcome.path, fine.path)):
                yield outcome.path

        for path in candidates():
            certificate = certify_path(path, world.clearance, L, floor, tolerances.max_certify_steps, separations)
            if certificate.certified:
                break
            log.info("path of %d states rejected by certification (%s)", len(path), certificate.reason)
        certify_time += time.perf_counter() - certify_began
        if not certificate.certified:
            tunnels += 1
            return None
        return EscapeResult(
            Verdict.ESCAPED,
            time.perf_counter() - began,
            checks,
            found_by=finder,
            plan_time_s=plan_time,
            probe_time_s=probe_time,
            probe_checks=probe_checks,
            certify_time_s=certify_time,
            attempts=attempts,
            tunnels_caught=tunnels,
            path=path,
            planned_path_length=shortcut.length_before,
            certify_steps=certificate.steps,
            min_clearance=certificate.min_clearance,
            message=f"{words} {certificate.steps} clearance steps",
            slab=slab,
            **common,
        )

    # -- a thin slab of free space (flat object under a palm or lid): plan in the plane first ------------
    slab = None if planar else measure_slab(world.is_free, start_state, L, resolution)
    checks += 0 if slab is None else slab.checks
    if slab is not None and slab.thin:
        share = SLAB_SHARE
        problem = EscapeProblem(world.is_free, start_state, L, center, goal_radius, resolution)
        planar_checks = None if settings.max_checks is None else max(1, int(share * settings.max_checks))
        outcome = plan_planar_escape(problem, PLANAR_PLANNER, share * settings.time_limit, rng, planar_checks)
        attempts += 1
        checks += outcome.checks
        plan_time += outcome.time_s
        if outcome.status is PlanStatus.EXACT:
            words = f"planar escape in a slab ({_slab_text(slab, L)}); certified in SE(3) in"
            result = certified_escape(outcome, Finder.SLAB, words)
            if result is not None:
                return result
    planar_attempts = attempts
    while attempts - planar_attempts <= MAX_REFINEMENTS:
        remaining = settings.time_limit - plan_time
        checks_left = None if settings.max_checks is None else settings.max_checks - (checks - probe_checks)
        if remaining <= 0 or (checks_left is not None and checks_left <= 0):
            break
        problem = EscapeProblem(
            is_valid=world.is_free,
            start=start_state,
            length_scale=L,
            center=center,
            goal_radius=goal_radius,
            resolution=resolution,
        )
        if planar:  # x, y and yaw only, lifted to SE(3) for certification
            outcome = plan_planar_escape(problem, settings.planner, remaining, rng, checks_left)
        else:
            outcome = plan_escape(problem, settings.planner, remaining, rng, checks_left)
        attempts += 1
        checks += outcome.checks
        plan_time += outcome.time_s
        if outcome.status is not PlanStatus.EXACT:
            break
        common["resolution"] = resolution
        result = certified_escape(outcome, Finder.PLANNER, "certified in")
        if result is not None:
            return result
        resolution /= REFINE_FACTOR
        log.info("refining the resolution to %.3g", resolution)
        common["resolution"] = resolution
    verdict = Verdict.UNCERTIFIED if tunnels else Verdict.NO_ESCAPE_FOUND
    limit = f"{settings.time_limit:g} s" + ("" if settings.max_checks is None else f" or {settings.max_checks} checks")
    budget = f"{settings.planner}{' in SE(2)' if planar else ''}, {limit}, {checks} states checked"
    message = (
        f"{tunnels} planner path(s) failed certification; budget {budget}"
        if tunnels
        else f"no escape found within budget: {budget}"
    )
    return EscapeResult(
        verdict,
        time.perf_counter() - began,
        checks,
        plan_time_s=plan_time,
        probe_time_s=probe_time,
        certify_time_s=certify_time,
        attempts=attempts,
        tunnels_caught=tunnels,
        message=message,
        slab=slab,
        **common,
    )
