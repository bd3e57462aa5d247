"""Four-pin placements from one top-view picture (the four-pin paper's pre-grasping stage).

The picture gives the workpiece's resting pose, position and yaw
(:mod:`cageplan.vision.pose`). The existing analysis
(:func:`cageplan.analytic.four_pin.rank_placements`) ranks gripper poses
``(x, y, yaw)`` in the resting pose's top-view frame by margin; here they
are carried into the table frame by the detected pose,

    centre_table = (x_d, y_d) + Rz(yaw_d) (x, y),    yaw_table = yaw + yaw_d,

and into the image by the camera (pins drawn where they meet the table).

A placement is only as good as the pose it was placed from. Its margin (the
pins' clearance from the resting pose's hull, and the object's width beyond
the pins' gap) must exceed what the picture can tell: the largest distance
between the observed outline and the fitted pose's, either way
(:func:`~cageplan.vision.pose.outline_deviation`), at least one pixel, in
metres at the object. Placements with less are dropped, not drawn: on the
piston set of ``bench/vision.py`` the analysis ranks placements with margins
of 0.02 mm around a standing piston seen at 0.83 mm per pixel, and a tenth
of a millimetre of pose error puts their pins inside it.
:func:`verify_placement` runs the 3D four-pin cage check (the ``four-pin``
cage type, escape queries with certification) on the detected pose.

This module imports the cage builders (for the 3D check): the vision
package's ``__init__`` does not import it, since the cage builders import the
package.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..analytic.four_pin import FourPinGripper, Placement, pins_in_object_frame, placement_grid, rank_placements
from .camera import PinholeCamera
from .pose import PoseEstimate, estimate_pose, outline_deviation

log = logging.getLogger(__name__)

#: Palm of the gripper written for ``--verify`` when none is given: the
#: values of ``effectors/four_pin_gripper.yaml`` (6 mm thick, 4 mm above the
#: object's top).
PALM_THICKNESS = 0.006
PALM_GAP = 0.004


@dataclass(frozen=True, eq=False)
class PlacedGripper:
    """One ranked placement, in every frame.

    Attributes
    ----------
    placement : Placement
        Gripper centre and yaw in the resting pose's top-view frame, and the margin.
    centre : (2,) float
        Gripper centre on the table (world x, y).
    yaw_deg : float
        Gripper yaw on the table.
    pins : (4, 2) float
        Pin centres on the table, in the order 1, 2, 3, 4.
    pins_image : (4, 2) float
        Their pixels where they meet the table (the undistorted picture).
    """

    placement: Placement
    centre: np.ndarray
    yaw_deg: float
    pins: np.ndarray
    pins_image: np.ndarray


@dataclass(frozen=True, eq=False)
class ImagePlacement:
    """Pin placements for the workpiece in one picture.

    Attributes
    ----------
    estimate : PoseEstimate
    gripper : FourPinGripper
    placements : tuple of PlacedGripper
        Caging placements whose margin the picture supports, best margin first.
    candidates : int
        Gripper poses of the grid that were tested.
    seconds : float
        Placement time (after the pose).
    required_margin : float
        The smallest margin kept (metres): the outline deviation, at least a pixel, at the object.
    dropped : int
        Caging placements whose margin was below it.
    """

    estimate: PoseEstimate
    gripper: FourPinGripper
    placements: tuple
    candidates: int
    seconds: float
    required_margin: float = 0.0
    dropped: int = 0


def placement_offsets(gripper: FourPinGripper, count: int) -> np.ndarray:
    """``count`` gripper-centre offsets: a near-square grid of half-width g/2 (as ``cageplan fourpin place``)."""
    from ..report.four_pin import placement_offsets as offsets

    return offsets(gripper, count)


def to_table(estimate: PoseEstimate, placement: Placement, gripper: FourPinGripper, camera: PinholeCamera):
    """A placement of the resting frame carried onto the table and into the picture."""
    best = estimate.best
    c, s = np.cos(np.radians(best.yaw_deg)), np.sin(np.radians(best.yaw_deg))
    rotation = np.array([[c, -s], [s, c]])
    centre = np.array([best.x, best.y]) + rotation @ np.array([placement.x, placement.y])
    local = pins_in_object_frame(gripper, np.array([[placement.x, placement.y, placement.yaw_deg]]))[0]
    pins = local @ rotation.T + np.array([best.x, best.y])
    image = camera.project(np.column_stack([pins, np.full(4, estimate.table_z)]))
    return PlacedGripper(placement, centre, float(placement.yaw_deg + best.yaw_deg), pins, image)


def place_from_image(
    mesh,
    image: np.ndarray,
    camera: PinholeCamera,
    gripper: FourPinGripper,
    *,
    table_z: float = 0.0,
    yaws: int = 20,
    offsets: int = 20,
    poses=None,
    estimate: PoseEstimate | None = None,
) -> ImagePlacement:
    """Resting pose, position, yaw and ranked pin placements of the workpiece in a picture.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The workpiece (any frame: its resting poses are computed).
    image : (h, w, 3) uint8
        BGR picture taken by ``camera``.
    camera : PinholeCamera
    gripper : FourPinGripper
        Pin radius and the open state's openings.
    table_z : float
    yaws, offsets : int
        The placement grid (the paper: 20 x 20), gripper yaws in [0, 180).
    poses : tuple of RestingPose, optional
    estimate : PoseEstimate, optional
        The pose, when it was already estimated from this picture.

    Raises
    ------
    GeometryError
        No object, several candidate objects, an object cut by the border.
    """
    estimate = estimate or estimate_pose(mesh, image, camera, table_z, poses=poses)
    began = time.perf_counter()
    best = estimate.best
    rest = best.pose
    grid = placement_grid(np.linspace(0.0, 180.0, yaws, endpoint=False), placement_offsets(gripper, offsets))
    ranked = rank_placements(rest.hull, rest.width, gripper, grid)
    ideal = camera.without_distortion()
    deviation = max(1.0, outline_deviation(mesh, best, ideal, estimate.mask, estimate.table_z))
    centre = np.array([best.x, best.y, estimate.table_z + 0.5 * rest.height])
    required = deviation * ideal.metres_per_pixel(centre)
    kept = [p for p in ranked if p.margin >= required]
    log.info(
        "%d of %d caging placements have a margin of at least %.3g (outline deviation %.2f pixels)",
        len(kept),
        len(ranked),
        required,
        deviation,
    )
    placed = tuple(to_table(estimate, p, gripper, ideal) for p in kept)
    return ImagePlacement(
        estimate, gripper, placed, len(grid), time.perf_counter() - began, required, len(ranked) - len(kept)
    )


def write_gripper_file(path: Path, gripper: FourPinGripper) -> Path:
    """A gripper YAML for the ``four-pin`` cage type with this pin radius and ratio, and the default palm."""
    path.write_text(
        "name: four-pin-from-image\n"
        "description: written by cageplan fourpin place --verify\n"
        f"pin_radius: {gripper.pin_radius!r}\n"
        f"opening_ratio: {gripper.opening_b / gripper.opening_a!r}\n"
        f"palm_thickness: {PALM_THICKNESS!r}\n"
        f"palm_gap: {PALM_GAP!r}\n"
    )
    return path


@dataclass(frozen=True, eq=False)
class Verification:
    """The 3D four-pin cage check of a placement on the detected pose.

    Attributes
    ----------
    result : EscapeResult
        The escape query at the gripper's opening.
    analytic_caged_max : float or None
        The four-pin lemma's bound for the detected pose under the palm.
    opening : float
    """

    result: object
    analytic_caged_max: float | None
    opening: float


def verify_placement(
    mesh,
    estimate: PoseEstimate,
    placed: PlacedGripper,
    gripper: FourPinGripper,
    gripper_file: Path,
    *,
    checks: int = 20_000,
    time_limit: float = 20.0,
    seed: int = 1,
) -> Verification:
    """Run the 3D four-pin cage check (``type: four-pin``) on the detected pose at the gripper's opening.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    estimate : PoseEstimate
    placed : PlacedGripper
    gripper : FourPinGripper
    gripper_file : Path
        Gripper YAML (:func:`write_gripper_file`).
    checks, time_limit, seed
        The escape query's budget (checks first: the same answer on any machine).
    """
    from ..api import default_settings, escape
    from ..cages import build_cage
    from ..geometry.shapes import Shape

    family = build_cage(
        "four-pin",
        Shape.from_mesh(mesh, source="workpiece"),
        object_pose=estimate.transform,
        gripper_file=str(gripper_file),
        gripper={"x": float(placed.centre[0]), "y": float(placed.centre[1]), "yaw": float(placed.yaw_deg)},
    )
    settings = default_settings(max_checks=checks, time_limit=time_limit, seed=seed)
    result = escape(family.scene(gripper.opening_a), settings, isolated=False)
    log.info("four-pin 3D check at a = %g: %s", gripper.opening_a, result.verdict.value)
    return Verification(result, family.analytic.get("analytic_caged_max"), gripper.opening_a)
