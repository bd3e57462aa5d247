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

Passes refine the minimum cell size from coarse to ``min_cell``, halving it
each time and keeping every classification and split of the earlier passes:
a cage with room to spare is proven at a coarse size in a fraction of the
time, and a pass that reaches the far region is cut short there.
"""

from __future__ import annotations

import enum
import logging
import time
from dataclasses import dataclass

import numpy as np

from ..query import QuerySettings, check_start, resolve_tolerances
from ..scene import Scene
from ..tolerances import DEFAULT_TOLERANCES, Tolerances
from ..world import CollisionWorld
from .cells import RotationKind, TranslationFrame, rotation_grid_for
from .classify import Classifier
from .flood import CellTree, PassOutcome, PassResult
from .obstacles import ObstacleField
from .spheres import DEFAULT_MAX_SPHERES, inner_spheres

log = logging.getLogger(__name__)

#: Default minimum cell slack, as a fraction of the object radius L.
DEFAULT_MIN_CELL = 0.01
#: Default ratio of the minimum slack away from pinches to the one at pinches.
DEFAULT_LOOSE = 4.0
#: The first pass's minimum slack, as a fraction of L (never below ``min_cell``).
COARSE_CELL = 0.25
#: Free cells near the start tried as the entry of a leak that no refinement can close.
LEAK_SEEDS = 4
#: Conservative-advancement steps allowed for the motion from the start into such a cell.
LEAK_CERTIFY_STEPS = 2_000
#: The root box's half-width exceeds the far sphere's radius by this fraction, so the box contains the sphere.
ROOT_MARGIN = 1e-6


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
        Smallest slack ``h + 2 sin(θ/2) max|c_i|`` of a cell that is still split; mixed cells at or below it count
        as free. ``None``: :data:`DEFAULT_MIN_CELL` times the object radius.
    budget_s : float
        Wall-time budget.
    max_cells : int
        Cell budget (memory: about :data:`~cageplan.proof.flood.CELL_BYTES` bytes per cell).
    contact : float or None
        Contact tolerance δ; ``None`` for the escape query's default.
    max_spheres : int
        Inner spheres of the object.
    coarse_cell : float or None
        The first pass's minimum slack (``None``: :data:`COARSE_CELL` times the object radius).
    loose : float
        Mixed cells where no inner sphere is pinched between two obstacles
        (:attr:`~cageplan.proof.classify.Classification.pinched`) stop at ``loose`` times the minimum slack:
        a passage narrower than the object is where a proof needs fine cells.
    """

    min_cell: float | None = None
    budget_s: float = 60.0
    max_cells: int = 4_000_000
    contact: float | None = None
    max_spheres: int = DEFAULT_MAX_SPHERES
    coarse_cell: float | None = None
    loose: float = DEFAULT_LOOSE


@dataclass(frozen=True)
class ProofResult:
    """What a proof attempt reports.

    Attributes
    ----------
    outcome : ProofOutcome
    slack : float
        The last pass's minimum slack: every mixed cell counted as free moves no inner sphere's centre farther than
        this (``h + 2 sin(θ/2) max|c_i|``, at most ``h + θ L``).
    cells : int
        Cells created.
    visited : int
        Cells in the start's component at the end.
    mixed_visited : int
        Of them, mixed cells counted as free.
    passes : int
    time_s : float
    memory_bytes : int
        Memory of the cell arrays.
    spheres : int
        Inner spheres of the object.
    rotation : str
        The rotation space: ``none``, ``s2`` or ``so3``.
    symmetry : int
        Order of the symmetry quotiented out.
    contact_tolerance : float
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
    message: str = ""
    history: tuple = ()

    @property
    def proven(self) -> bool:
        return self.outcome is ProofOutcome.PROVEN


def far_region(scene: Scene, tolerances: Tolerances = DEFAULT_TOLERANCES) -> tuple[np.ndarray, float]:
    """Centre and radius of the escape query's far region (``|t - centre| >= radius``)."""
    center, effector_radius = scene.effector_sphere()
    return center, effector_radius + scene.object_radius * (1.0 + tolerances.goal_margin)


def _leaks_for_good(tree, world, start, center, radius, deadline, resolved, L, tries: int = LEAK_SEEDS) -> bool:
    """Whether no finer pass can prove the cage: a certified straight motion from the start enters a free leaf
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


def slack_schedule(coarse: float, finest: float) -> list[float]:
    """Minimum slacks of the passes: ``coarse`` halved until ``finest`` (which ends the list)."""
    levels = []
    value = max(coarse, finest)
    while value > finest * (1.0 + 1e-12):
        levels.append(value)
        value *= 0.5
    return levels + [finest]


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
    began = time.perf_counter()
    deadline = began + settings.budget_s
    L = scene.object_radius
    resolved = resolve_tolerances(scene, QuerySettings(contact=settings.contact), tolerances)
    contact = resolved["contact_tolerance"]
    world = CollisionWorld(scene, contact=contact, margin=resolved["margin"])
    start = check_start(world, scene.object.name)
    grid = rotation_grid_for(scene.object.shape)
    common = dict(rotation=grid.kind.value, symmetry=grid.order, contact_tolerance=contact)
    if not start.ok:
        return ProofResult(
            ProofOutcome.INVALID_START, float("nan"), 0, 0, 0, 0, time.perf_counter() - began, message=start.message,
            **common
        )
    center, radius = far_region(scene, tolerances)
    position = scene.object.pose[:3, 3]
    if np.linalg.norm(position - center) >= radius:
        return ProofResult(
            ProofOutcome.NOT_PROVEN, 0.0, 0, 0, 0, 0, time.perf_counter() - began,
            message="the start already lies in the far region", **common
        )
    spheres = inner_spheres(scene.object.shape.offset(-contact), max_spheres=settings.max_spheres)
    classifier = Classifier(spheres, ObstacleField.from_scene(scene))
    frame = TranslationFrame(np.asarray(center, dtype=np.float64), radius * (1.0 + ROOT_MARGIN))
    tree = CellTree(frame, grid, classifier, position, scene.object.pose[:3, :3])
    finest = settings.min_cell if settings.min_cell is not None else DEFAULT_MIN_CELL * L
    coarse = settings.coarse_cell if settings.coarse_cell is not None else COARSE_CELL * L
    history: list[PassResult] = []
    outcome = ProofOutcome.NOT_PROVEN
    leaked = False
    for min_slack in slack_schedule(coarse, finest):
        result = tree.flood(min_slack, center, radius, deadline, settings.max_cells, settings.loose)
        history.append(result)
        log.info(
            "proof pass at slack %.3g: %s, %d cells, %d visited (%d mixed), %.2f s",
            min_slack, result.outcome.value, tree.size, result.visited, result.mixed_visited, result.time_s,
        )
        if result.outcome is PassOutcome.PROVEN:
            outcome = ProofOutcome.PROVEN
            break
        if result.outcome is PassOutcome.BUDGET:
            outcome = ProofOutcome.BUDGET_EXHAUSTED
            break
        if result.outcome is PassOutcome.START_BLOCKED:
            outcome = ProofOutcome.INVALID_START
            break
        if min_slack > finest and _leaks_for_good(tree, world, start, center, radius, deadline, resolved, L):
            log.info("free cells alone reach the far region: no finer pass can prove the cage")
            leaked = True
            break
    last = history[-1]
    elapsed = time.perf_counter() - began
    if outcome is ProofOutcome.PROVEN:
        message = f"proven: the start's component ({last.visited} cells) never reaches the far region"
    elif outcome is ProofOutcome.BUDGET_EXHAUSTED:
        limit = "time" if time.perf_counter() > deadline else "cells"
        message = f"budget exhausted ({limit}: {settings.budget_s:g} s, {settings.max_cells} cells) at slack {last.min_slack:.3g}"
    elif outcome is ProofOutcome.INVALID_START:
        message = "the cell holding the start is blocked: the start pose collides"
    elif leaked:
        message = (
            f"not proven: at slack {last.min_slack:.3g} free cells alone join the start to the far region, "
            "so no finer cells can prove the cage"
        )
    else:
        message = f"not proven: at slack {last.min_slack:.3g} the start's component reaches the far region"
    return ProofResult(
        outcome,
        last.min_slack,
        tree.size,
        last.visited,
        last.mixed_visited,
        len(history),
        elapsed,
        memory_bytes=tree.memory_bytes,
        spheres=len(spheres),
        message=message,
        history=tuple(history),
        **common,
    )


__all__ = ["ProofOutcome", "ProofResult", "ProofSettings", "RotationKind", "far_region", "prove_cage"]
