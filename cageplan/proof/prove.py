"""``prove_cage``: a sound proof that the object cannot reach the far region.

The proof floods an over-approximation of the object's free space
(:mod:`cageplan.proof.flood`) built from cells that are provably blocked
(:mod:`cageplan.proof.classify`). If the start's component never reaches the
far region of the escape query (:func:`cageplan.query.run_query`: the object's
centre an object radius, plus the goal margin, beyond the effectors'
bounding sphere) the cage is proven: no path of the certified shape (the
object eroded by the contact tolerance δ) with positive clearance leaves, so
no certified escape exists. Otherwise the answer is "not proven", never
"escapes".

Refinement: every cell has a depth target (a mixed cell is split until its
parts are blocked or no deeper than it, :mod:`cageplan.proof.flood`). The
targets go from coarse to ``min_cell``, halving at each level; at each level a
flood runs, and when it reaches the far region the mixed cells on the chain of
cells it went through, and around that chain, also get half their depth as
their target (refinement guided by the counterexample). Every classification
and split is kept from one flood to the next. At the last level floods repeat
until one closes (proven), until a leak runs through cells that no flood will
split (not proven), or until the budget is spent. Measured on the sphere among
pins and the torus under a low palm, one leak-guided flood per level was
faster than three, and than leak-guided refinement from a single coarse level
(which needed fifty floods for the torus where the schedule needs three); on
the torus under a fingertip at 0.75 of its threshold, leak-guided floods at the
coarsest level took 30 floods and 544k cells where the schedule took 2 floods
and 242k cells.

Stages: any subset of the inner spheres gives a sound proof, and a ball
``B(c, ρ)`` inside the object contains, at every orientation, the ball of
radius ``ρ - |c|`` about the centre. The first stage uses that one central ball
(the largest such) with no rotation cells at all: a cube among pins is then
a three-dimensional problem. Then, when every effector has an axial core
(:mod:`cageplan.proof.symmetry`), the axial stage proves the cage of the cores
over a half-plane of positions: one dimension fewer (the torus under a
fingertip: 4 instead of 5). The full stage (every inner sphere, the rotation
grid of the object's symmetry, all of space) runs when neither decided.
"""

from __future__ import annotations

import enum
import logging
import time
from dataclasses import dataclass, replace

import numpy as np

from ..errors import GeometryError
from ..query import QuerySettings, check_start, resolve_tolerances
from ..scene import Scene
from ..tolerances import DEFAULT_TOLERANCES, Tolerances
from ..world import CollisionWorld
from .cells import RotationGrid, RotationKind, TranslationFrame
from .classify import Classifier
from .flood import CellTree, PassOutcome, PassResult
from .mesh_symmetry import object_rotation_grid, symmetric_spheres
from .obstacles import ObstacleField
from .spheres import DEFAULT_MAX_SPHERES, InnerSpheres, inner_spheres
from .symmetry import axial_reduction

log = logging.getLogger(__name__)

#: Default minimum cell size (uncertainty of a pair's distance over a cell), as a fraction of the object radius L.
DEFAULT_MIN_CELL = 0.01
#: Every cell's initial target, as a fraction of L (never below ``min_cell``).
COARSE_CELL = 0.125
#: Default number of floods refined along leaks per level of targets.
DEFAULT_LEAK_FLOODS = 1
#: Default number of leaks refined after each flood.
DEFAULT_LEAKS_PER_PASS = 1
#: A central ball smaller than this fraction of L is not worth a stage of its own.
CENTRAL_BALL_FRACTION = 0.25
#: Share of the remaining budget the central-ball stage may use when a full stage follows.
CENTRAL_STAGE_SHARE = 0.3
#: Share of the remaining budget the axial stage may use: all of it. The full stage follows only when the axial one
#: is decided unproven with time left (a core lost what cages): when the axial stage runs out of budget, the full
#: stage, one dimension more, was never seen to do better (torus under a fingertip).
AXIAL_STAGE_SHARE = 1.0
#: Floods between two searches for a leak of free cells that no refinement can close.
LEAK_CHECK_EVERY = 8
#: Free cells near the start tried as the entry of a leak that no refinement can close.
LEAK_SEEDS = 4
#: Conservative-advancement steps allowed for the motion from the start into such a cell.
LEAK_CERTIFY_STEPS = 500
#: The root box's half-width exceeds the far sphere's radius by this fraction, so the box contains the sphere.
ROOT_MARGIN = 1e-6
#: A :class:`ProofChain`'s first root box, in far-region radii: room for the wider separations after it. A power
#: of two keeps the cell boundaries of a single proof's dyadic grid (at 1.5 the torus under a fingertip took 3x
#: the cells).
CHAIN_FRAME_GROWTH = 2.0
#: A reseated tree may grow to this many times the cells it took over (and at least :data:`REUSE_CELL_FLOOR`)
#: before it is dropped for a fresh one: a tree that must grow that much gains little from what it kept.
REUSE_CELL_FACTOR = 4
REUSE_CELL_FLOOR = 50_000


class ProofOutcome(enum.Enum):
    """The answer of a proof attempt."""

    PROVEN = "proven"  #: no escape exists (sound)
    NOT_PROVEN = "not_proven"  #: the over-approximation at the finest size reaches the far region
    BUDGET_EXHAUSTED = "budget_exhausted"  #: time or cells ran out before the finest size was decided
    INVALID_START = "invalid_start"  #: the object penetrates a body at the start: nothing to prove


@dataclass(frozen=True)
class ProofSettings:
    """Budget and resolution of a proof, in scene units (``None``: derived from the scene).

    Attributes
    ----------
    min_cell : float or None
        Smallest uncertainty of a mixed cell that is still split (for every inner sphere and obstacle in reach,
        half the range of the distance bound over the cell plus the rotation term ``2 sin(θ/2) |c_i|``); mixed
        cells at or below it count as free. ``None``: :data:`DEFAULT_MIN_CELL` times the object radius.
    budget_s : float
        Wall-time budget.
    max_cells : int
        Cell budget (memory: :attr:`ProofResult.memory_bytes` reports the use).
    contact : float or None
        Contact tolerance δ; ``None`` for the escape query's default.
    max_spheres : int
        Inner spheres of the object.
    coarse_cell : float or None
        Every cell's initial target (``None``: :data:`COARSE_CELL` times the object radius).
    leaks_per_pass : int
        A flood that reaches the far region goes on until this many cells reach it (or it has visited twice the
        cells it had at the first); the cells along all those leaks are refined before the next flood.
    leak_floods : int
        Floods refined along their leaks at each level of targets before every target is halved (the last level,
        ``min_cell``, goes on until the proof is decided).
    central_ball : bool
        Try the rotation-free central ball first (see the module docstring).
    axial : bool
        Try the scene's axial cores over a half-plane of positions before the full scene
        (:mod:`cageplan.proof.symmetry`), when every effector has a core.
    """

    min_cell: float | None = None
    budget_s: float = 60.0
    max_cells: int = 4_000_000
    contact: float | None = None
    max_spheres: int = DEFAULT_MAX_SPHERES
    coarse_cell: float | None = None
    leaks_per_pass: int = DEFAULT_LEAKS_PER_PASS
    leak_floods: int = DEFAULT_LEAK_FLOODS
    central_ball: bool = True
    axial: bool = True


@dataclass(frozen=True)
class ProofResult:
    """What a proof attempt reports.

    Attributes
    ----------
    outcome : ProofOutcome
    slack : float
        The largest ``h + 2 sin(θ/2) L <= h + θ L`` over the mixed cells the deciding flood counted as free
        (``h`` a box's half-diagonal, ``θ`` its rotation cell's radius, ``L`` the object radius): how far an object
        point can move within the coarsest such cell. 0 when it counted none.
    cells : int
        Cells created (all stages), cells taken over from the previous separation of a :class:`ProofChain`
        included.
    reused_cells : int
        Of them, cells taken over (their splits, targets and neighbour lists; classified again).
    visited : int
        Cells in the start's component in the last flood.
    mixed_visited : int
        Of them, mixed cells counted as free.
    passes : int
        Floods (all stages).
    time_s : float
    memory_bytes : int
        Memory of the cell arrays of the largest stage.
    spheres : int
        Inner spheres of the stage that decided (1 for the central ball).
    rotation : str
        The rotation space of that stage: ``none``, ``s2`` or ``so3``.
    symmetry : int
        Order of the symmetry it quotients out.
    contact_tolerance : float
    min_cell : float
        The minimum cell size used (:attr:`ProofSettings.min_cell`, resolved).
    stage : str
        ``central`` (the rotation-free central ball), ``axial`` (the axial cores over a half-plane) or ``full``.
    message : str
    history : tuple of PassResult
    """

    outcome: ProofOutcome
    slack: float
    cells: int
    visited: int
    mixed_visited: int
    passes: int
    time_s: float
    memory_bytes: int = 0
    spheres: int = 0
    rotation: str = ""
    symmetry: int = 1
    contact_tolerance: float = 0.0
    min_cell: float = 0.0
    stage: str = ""
    message: str = ""
    history: tuple = ()
    reused_cells: int = 0

    @property
    def proven(self) -> bool:
        return self.outcome is ProofOutcome.PROVEN


def far_region(scene: Scene, tolerances: Tolerances = DEFAULT_TOLERANCES) -> tuple[np.ndarray, float]:
    """Centre and radius of the escape query's far region (``|t - centre| >= radius``)."""
    center, effector_radius = scene.effector_sphere()
    return center, effector_radius + scene.object_radius * (1.0 + tolerances.goal_margin)


def central_ball(spheres: InnerSpheres) -> InnerSpheres:
    """The largest ball about the object's centre that the inner spheres contain at every orientation.

    ``B(c, ρ)`` contains ``B(0, ρ - |c|)``, which turns with the object onto itself.
    """
    radius = float((spheres.radii - np.linalg.norm(spheres.centres, axis=1)).max())
    return InnerSpheres(np.zeros((1, 3)), np.array([radius]))


@dataclass(frozen=True)
class _Stage:
    """One proof attempt's outcome."""

    outcome: ProofOutcome
    tree: CellTree
    history: tuple
    leaked: bool


def _leaks_for_good(tree, world, start, center, radius, deadline, resolved, L, tries: int = LEAK_SEEDS) -> bool:
    """Whether no refinement can prove the cage: a certified straight motion from the start enters a free leaf
    from which free leaves alone reach the far region.

    The motion's poses are valid, so every later flood visits the cells along it (the argument of
    :mod:`cageplan.proof.flood`), that free leaf included, and goes on through the free leaves, which are final.
    """
    from ..certify import certify_path
    from ..geometry.transforms import matrix_to_quat

    free = tree.visited_free()
    if len(free) == 0:
        return False
    clearance = world.clearance(start.position, start.quat)
    if clearance <= 0:
        return False
    floor = min(resolved["clearance_floor"], 0.5 * clearance)
    positions, rotations = tree.centre_poses(free, world.scene.object.pose[:3, :3])
    order = np.argsort(np.linalg.norm(positions - start.position, axis=1))[:tries]
    begin = np.concatenate([start.position, start.quat])
    for index in order:
        end = np.concatenate([positions[index], matrix_to_quat(rotations[index])])
        certificate = certify_path(np.stack([begin, end]), world.clearance, L, floor, LEAK_CERTIFY_STEPS)
        if certificate.certified:
            return tree.free_leak(free[index : index + 1], center, radius, deadline)
    return False


def target_schedule(coarse: float, finest: float) -> list[float]:
    """Global targets of the levels: ``coarse`` halved until ``finest`` (which ends the list)."""
    levels = []
    value = max(coarse, finest)
    while value > finest * (1.0 + 1e-12):
        levels.append(value)
        value *= 0.5
    return levels + [finest]


def _attempt(tree: CellTree, settings: ProofSettings, finest: float, goal, deadline: float, leak_check) -> _Stage:
    """Flood, refining along leaks for a few floods per level of a coarse-to-fine schedule of targets, until the
    cage is proven, a leak is final, or the budget is spent."""
    center, radius = goal
    history: list[PassResult] = []
    levels = target_schedule(float(tree.target[tree.roots].max()), finest)
    for level, target in enumerate(levels):
        np.minimum(tree.target[: tree.size], target, out=tree.target[: tree.size])
        for _ in range(settings.leak_floods if level < len(levels) - 1 else 1 << 30):
            result = tree.flood(
                finest, center, radius, deadline, settings.max_cells, max_escapes=settings.leaks_per_pass
            )
            history.append(result)
            log.debug(
                "proof flood %d (target %.3g): %s, %d cells, %d visited (%d mixed), %.2f s",
                len(history),
                target,
                result.outcome.value,
                tree.size,
                result.visited,
                result.mixed_visited,
                result.time_s,
            )
            if result.outcome is PassOutcome.PROVEN:
                return _Stage(ProofOutcome.PROVEN, tree, tuple(history), False)
            if result.outcome is PassOutcome.BUDGET:
                return _Stage(ProofOutcome.BUDGET_EXHAUSTED, tree, tuple(history), False)
            if result.outcome is PassOutcome.START_BLOCKED:
                return _Stage(ProofOutcome.INVALID_START, tree, tuple(history), False)
            if tree.focus(result.escapes, finest) == 0:
                # the leak runs through cells no flood will split: every later flood finds it again
                return _Stage(ProofOutcome.NOT_PROVEN, tree, tuple(history), False)
            if len(history) % LEAK_CHECK_EVERY == 0 and leak_check(tree, deadline, goal):
                return _Stage(ProofOutcome.NOT_PROVEN, tree, tuple(history), True)
    return _Stage(ProofOutcome.NOT_PROVEN, tree, tuple(history), False)


def prove_cage(
    scene: Scene, settings: ProofSettings = ProofSettings(), tolerances: Tolerances = DEFAULT_TOLERANCES
) -> ProofResult:
    """Try to prove that the object of ``scene`` cannot escape.

    Parameters
    ----------
    scene : Scene
        The escape query's scene.
    settings : ProofSettings
    tolerances : Tolerances
        Relative defaults (contact tolerance, goal margin), as for the escape query.

    Returns
    -------
    result : ProofResult
    """
    return _prove(scene, settings, tolerances, None, 1.0)


class ProofChain:
    """Proofs of one object at a sequence of separations, each taking over the cells of the one before.

    A stage's tree (:class:`~cageplan.proof.flood.CellTree`) is reseated in the next scene
    (:meth:`~cageplan.proof.flood.CellTree.reseat`: its cells, splits, depth targets and neighbour lists stay;
    every cell is classified again against the moved obstacles) when that scene allows it: the same object and
    inner spheres, the same obstacles by count, a root box that holds the new far region (the first root box is
    :data:`CHAIN_FRAME_GROWTH` times the far region, so that wider separations still fit), and for the axial
    stage the same axis. Otherwise the stage starts from its roots, as :func:`prove_cage` does. A tree that has
    grown past half of ``max_cells`` is not taken over. A reseated tree that does not prove the cage (unless a
    certified free leak shows that nothing can), or grows past :data:`REUSE_CELL_FACTOR` times the cells it took
    over, is dropped for a fresh one within the same budget: its splits were chosen for another scene, and on the
    torus under a low palm a chain's tree left a leak at 0.9375 of the threshold that a fresh tree closed. A chain
    is therefore never less tight than fresh proofs with the time left.

    Parameters
    ----------
    settings : ProofSettings
    tolerances : Tolerances
    """

    def __init__(self, settings: ProofSettings = ProofSettings(), tolerances: Tolerances = DEFAULT_TOLERANCES):
        self.settings, self.tolerances = settings, tolerances
        self._trees: dict = {}

    @property
    def trees(self) -> dict:
        """The last proof's trees by stage name (``central``, ``axial``, ``full``)."""
        return {name: kept[0] for name, kept in self._trees.items()}

    def prove(self, scene: Scene) -> ProofResult:
        """Prove the cage of ``scene`` (see :func:`prove_cage`), reusing the previous proof's cells."""
        return _prove(scene, self.settings, self.tolerances, self._trees, CHAIN_FRAME_GROWTH)


def _reusable(memory, name, spheres, grid, centre, radius, axial, max_cells: int) -> CellTree | None:
    """The remembered tree of stage ``name`` if it can be reseated for this goal (see :class:`ProofChain`)."""
    if memory is None or name not in memory:
        return None
    tree, kept_spheres = memory[name]
    frame = tree.frame
    fits = np.linalg.norm(np.asarray(centre) - frame.centre) + radius * (1.0 + ROOT_MARGIN) <= frame.half
    same = (
        tree.grid.kind is grid.kind
        and tree.grid.flip == grid.flip
        and np.array_equal(tree.grid.group, grid.group)
        and np.array_equal(kept_spheres.centres, spheres.centres)
        and np.array_equal(kept_spheres.radii, spheres.radii)
    )
    on_axis = not axial or bool(np.all(frame.centre[:2] == np.asarray(centre)[:2]))
    if fits and same and on_axis and tree.size <= max_cells // 2:
        return tree
    return None


def _prove(scene, settings, tolerances, memory, growth: float) -> ProofResult:
    """:func:`prove_cage`, taking over and leaving trees in ``memory`` (``None``: none) by stage."""
    began = time.perf_counter()
    deadline = began + settings.budget_s
    L = scene.object_radius
    resolved = resolve_tolerances(scene, QuerySettings(contact=settings.contact), tolerances)
    contact = resolved["contact_tolerance"]
    world = CollisionWorld(scene, contact=contact, margin=resolved["margin"])
    start = check_start(world, scene.object.name)
    grid = object_rotation_grid(scene.object.shape)
    finest = settings.min_cell if settings.min_cell is not None else DEFAULT_MIN_CELL * L
    common = dict(contact_tolerance=contact, min_cell=finest)

    def before_any_cell(outcome: ProofOutcome, message: str) -> ProofResult:
        """A result decided before the first cell: nothing was built."""
        return ProofResult(
            outcome,
            cells=0,
            visited=0,
            mixed_visited=0,
            passes=0,
            time_s=time.perf_counter() - began,
            message=message,
            rotation=grid.kind.value,
            slack=0.0,
            **common,
        )

    if not start.ok:
        return before_any_cell(ProofOutcome.INVALID_START, start.message)
    center, radius = far_region(scene, tolerances)
    position, rotation = scene.object.pose[:3, 3], scene.object.pose[:3, :3]
    if np.linalg.norm(position - center) >= radius:
        return before_any_cell(ProofOutcome.NOT_PROVEN, "the start already lies in the far region")
    try:
        certified = scene.object.shape.offset(-contact)
        spheres = inner_spheres(certified, max_spheres=settings.max_spheres)
        # the grid identifies R with R g: every ball must lie inside every image g O (mesh_symmetry.symmetric_spheres)
        spheres = symmetric_spheres(spheres, certified, grid.group)
    except GeometryError as error:  # nothing to block with: the proof cannot start, which proves nothing
        return before_any_cell(ProofOutcome.NOT_PROVEN, f"not proven: no inner spheres ({error})")
    field = ObstacleField.from_scene(scene)
    coarse = max(settings.coarse_cell if settings.coarse_cell is not None else COARSE_CELL * L, finest)

    def leak_check(tree, stage_deadline, goal):
        return _leaks_for_good(tree, world, start, *goal, stage_deadline, resolved, L)

    stages = []
    ball = central_ball(spheres)
    if settings.central_ball and grid.kind is not RotationKind.NONE and ball.radii[0] >= CENTRAL_BALL_FRACTION * L:
        stages.append(("central", ball, RotationGrid(RotationKind.NONE), field, None, CENTRAL_STAGE_SHARE))
    reduction = axial_reduction(scene, center, radius) if settings.axial else None
    if reduction is not None:
        log.info(
            "proof: axial stage about the vertical through (%.4g, %.4g); cores: kept %s, trimmed %s, left out %s",
            reduction.centre[0],
            reduction.centre[1],
            reduction.kept,
            reduction.trimmed,
            reduction.dropped,
        )
        stages.append(("axial", spheres, grid, reduction.field, reduction, AXIAL_STAGE_SHARE))
    stages.append(("full", spheres, grid, field, None, 1.0))
    cells = passes = memory_bytes = reused = abandoned = 0
    for name, used, stage_grid, stage_field, stage_reduction, share in stages:
        now = time.perf_counter()
        stage_deadline = now + share * max(0.0, deadline - now)
        if stage_reduction is not None:
            stage_position, stage_rotation = stage_reduction.start_position, stage_reduction.start_rotation
            goal = (stage_reduction.centre, stage_reduction.radius)
        else:
            stage_position, stage_rotation, goal = position, rotation, (center, radius)
        classifier = Classifier(used, stage_field)
        axial = stage_reduction is not None
        tree = _reusable(memory, name, used, stage_grid, goal[0], goal[1], axial, settings.max_cells)
        stage = None
        if tree is not None:
            kept = tree.reseat(classifier, stage_position, stage_rotation)
            # a reseated tree that does not prove the cage, or grows far past its size, is dropped for a fresh one
            # within the same budget (see ProofChain): its splits were chosen for another scene
            limit = min(settings.max_cells, max(REUSE_CELL_FACTOR * kept, REUSE_CELL_FLOOR))
            stage = _attempt(tree, replace(settings, max_cells=limit), finest, goal, stage_deadline, leak_check)
            settled = stage.outcome in (ProofOutcome.PROVEN, ProofOutcome.INVALID_START) or stage.leaked
            if settled or time.perf_counter() >= stage_deadline:
                reused += kept
            else:
                log.info(
                    "proof stage %s: the reseated tree ended %s at %d cells; starting a fresh one",
                    name,
                    stage.outcome.value,
                    tree.size,
                )
                cells, passes, abandoned = cells + tree.size, passes + len(stage.history), tree.size
                stage = None
        if stage is None:
            tree = CellTree(
                TranslationFrame(np.asarray(goal[0], dtype=np.float64), goal[1] * growth * (1.0 + ROOT_MARGIN)),
                stage_grid,
                classifier,
                stage_position,
                stage_rotation,
                target=coarse,
                axial=axial,
                lever=L,
            )
            stage = _attempt(tree, settings, finest, goal, stage_deadline, leak_check)
        if memory is not None:
            memory[name] = (tree, used)
        cells, passes = cells + tree.size, passes + len(stage.history)
        memory_bytes = max(memory_bytes, tree.memory_bytes)
        log.info("proof stage %s: %s, %d cells, %d floods", name, stage.outcome.value, tree.size, len(stage.history))
        if stage.outcome in (ProofOutcome.PROVEN, ProofOutcome.INVALID_START):
            break
        if name == "axial" and stage.outcome is ProofOutcome.BUDGET_EXHAUSTED:
            break
    last = stage.history[-1]
    timed_out = time.perf_counter() > deadline
    if stage.outcome is ProofOutcome.PROVEN:
        message = f"proven ({name} stage): the start's component ({last.visited} cells) never reaches the far region"
    elif stage.outcome is ProofOutcome.BUDGET_EXHAUSTED:
        limit = "time" if timed_out else "cells"
        message = f"budget exhausted ({limit}: {settings.budget_s:g} s, {settings.max_cells} cells)"
    elif stage.outcome is ProofOutcome.INVALID_START:
        message = "the cell holding the start is blocked: the start pose collides"
    elif stage.leaked:
        message = "not proven: free cells alone join the start to the far region, so no refinement can prove the cage"
    else:
        message = (
            "not proven: a leak to the far region runs through cells no refinement will split "
            f"(free, or mixed at the minimum size {finest:.3g})"
        )
    if reused:
        message += f"; {reused} cells taken over from the previous separation"
    if abandoned:
        message += f"; the previous separation's cells, reseated, did not prove it ({abandoned} cells): started over"
    return ProofResult(
        stage.outcome,
        cells=cells,
        visited=last.visited,
        mixed_visited=last.mixed_visited,
        passes=passes,
        time_s=time.perf_counter() - began,
        memory_bytes=memory_bytes,
        spheres=len(stage.tree.classifier.spheres),
        rotation=stage.tree.grid.kind.value,
        symmetry=stage.tree.grid.order,
        stage=name,
        message=message,
        history=stage.history,
        slack=last.motion,
        reused_cells=reused,
        **common,
    )


__all__ = ["ProofChain", "ProofOutcome", "ProofResult", "ProofSettings", "central_ball", "far_region", "prove_cage"]
