"""Thin-slab puzzles: a flat plate on a table under a lid, among vertical discs that a separation moves apart.

The plate (a T-, L-, H-, U- or cross-shaped polygon, extruded) lies on the
table with ``lid_clearance`` of room above it, so it can only slide and turn
in the plane: the free space is a thin slab of SE(3). The discs are vertical
cylinders from the table to the lid, each on a fixed ray from the plate's
reference point. At ``s = 0`` each one touches the plate; at separation ``s``
each has moved ``s`` further out along its ray. Growing ``s`` widens every
gap, so escapes are monotone in ``s``.

The same puzzle is two things: a cageplan config (:func:`puzzle_config`, the
3D question) and a planar one (:meth:`SlabPuzzle.discs_at`, for the exact
oracle :func:`~cageplan.planar.free_space.escape_threshold`). The tests and
``bench/thin_slab.py`` compare the two answers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely import affinity
from shapely.geometry import Polygon

from . import polygons
from .free_space import Disc

#: Room between the plate's top and the lid (metres): the slab of the issue's measurement.
LID_CLEARANCE = 0.0005
#: Thickness of the plates (metres).
PLATE_THICKNESS = 0.004


@dataclass(frozen=True)
class SlabPuzzle:
    """One puzzle.

    Attributes
    ----------
    name : str
    polygon : shapely.geometry.Polygon
        The plate's outline in its frame (reference point at the origin), metres.
    disc_radius : float
    disc_angles : tuple of float
        Radians: disc ``i`` is centred at ``(d_i + s) (cos a_i, sin a_i)``.
    disc_offsets : tuple of float
        The ``d_i``: where disc ``i`` touches the plate at its start (see :func:`touching_offsets`).
    yaw : float
        The plate's start yaw (radians) about its reference point, which starts at the origin.
    thickness, lid_clearance : float
    """

    name: str
    polygon: Polygon
    disc_radius: float
    disc_angles: tuple
    disc_offsets: tuple
    yaw: float = 0.0
    thickness: float = PLATE_THICKNESS
    lid_clearance: float = LID_CLEARANCE

    @property
    def start_polygon(self) -> Polygon:
        """The outline at its start pose (turned by ``yaw``)."""
        return affinity.rotate(self.polygon, self.yaw, origin=(0.0, 0.0), use_radians=True)

    def discs_at(self, separation: float) -> list:
        """The planar discs at separation ``s``."""
        return [
            Disc(((d + separation) * math.cos(a), (d + separation) * math.sin(a)), self.disc_radius)
            for a, d in zip(self.disc_angles, self.disc_offsets)
        ]

    def mesh(self):
        """The plate as a trimesh, from the table top (z = 0) to ``thickness``, at its start pose."""
        import trimesh

        return trimesh.creation.extrude_polygon(self.start_polygon, self.thickness)


#: The catalogue's plate outlines (metres), by name: 90-110 mm plates with 20-25 mm arms.
OUTLINES = {
    "T": lambda: polygons.t_shape(0.110, 0.025, 0.025, 0.075),
    "L": lambda: polygons.l_shape(0.110, 0.090, 0.025),
    "H": lambda: polygons.h_shape(0.100, 0.100, 0.020, 0.020),
    "U": lambda: polygons.u_shape(0.100, 0.100, 0.020),
    "cross": lambda: polygons.cross_shape(0.110, 0.025),
}


@dataclass(frozen=True)
class PuzzleSpec:
    """One catalogue entry: an outline of :data:`OUTLINES`, a disc radius and three disc rays.

    Attributes
    ----------
    shape : str
    radius : float
        Metres.
    angles_deg : tuple of float
        The rays, degrees.
    """

    shape: str
    radius: float
    angles_deg: tuple

    def puzzle(self) -> SlabPuzzle:
        """The puzzle, its discs touching the plate at ``s = 0``."""
        outline = OUTLINES[self.shape]()
        angles = tuple(math.radians(a) for a in self.angles_deg)
        name = f"{self.shape}-r{self.radius * 1e3:g}-" + "-".join(f"{a:g}" for a in self.angles_deg)
        return SlabPuzzle(name, outline, self.radius, angles, touching_offsets(outline, angles, self.radius))


def puzzle_config(puzzle: SlabPuzzle, mesh_file: Path, separation: dict, planner: dict | None = None) -> dict:
    """A cageplan config (a mapping for :func:`~cageplan.config.load_config`) of one puzzle.

    Parameters
    ----------
    puzzle : SlabPuzzle
    mesh_file : Path
        Where :meth:`SlabPuzzle.mesh` was written (an STL); the config names it.
    separation : dict
        The cage's ``separation`` entry, e.g. ``{"values": [0.03]}``.
    planner : dict, optional
        The cage's ``planner`` entry (default: the shared defaults).
    """
    height = puzzle.thickness + puzzle.lid_clearance
    effectors = [
        {
            "name": f"disc{i}",
            "primitive": {"type": "cylinder", "radius": puzzle.disc_radius, "height": height},
            "pose": {"position": [d * math.cos(a), d * math.sin(a), 0.5 * height]},
            "direction": [math.cos(a), math.sin(a), 0.0],
        }
        for i, (a, d) in enumerate(zip(puzzle.disc_angles, puzzle.disc_offsets))
    ]
    slab = {"primitive": {"type": "box", "extents": [1.0, 1.0, 0.01]}}
    cage = {
        "name": puzzle.name,
        "type": "custom",
        "object": "plate",
        "environment": [
            {**slab, "name": "table", "pose": {"position": [0.0, 0.0, -0.005]}},
            {**slab, "name": "lid", "pose": {"position": [0.0, 0.0, height + 0.005]}},
        ],
        "effectors": effectors,
        "separation": separation,
        "contact_separation": 0.0,
    }
    if planner is not None:
        cage["planner"] = planner
    return {"units": "m", "objects": {"plate": {"mesh": str(mesh_file)}}, "cages": [cage]}


def _point(x: float, y: float):
    from shapely.geometry import Point

    return Point(x, y)


def touching_offsets(outline: Polygon, angles, radius: float) -> tuple:
    """For each ray angle, the centre distance at which a disc of ``radius`` coming in from outside first touches."""
    return tuple(_clear_distance(outline, a, radius) for a in angles)


def _clear_distance(outline: Polygon, angle: float, radius: float) -> float:
    """Largest centre distance along ``angle`` at which a disc of ``radius`` still overlaps ``outline``.

    Walked inward from outside in 0.1 mm steps (a non-convex outline may let a
    disc clear it, then overlap again further in), then bisected to 1 µm.
    """
    from ..bisection import bisect_transition, step_until_fails

    direction = np.array([math.cos(angle), math.sin(angle)])
    far = float(np.max(np.linalg.norm(np.asarray(outline.exterior.coords), axis=1))) + radius + 1e-3

    def clear(distance: float) -> bool:
        return outline.distance(_point(*(distance * direction))) >= radius and not outline.contains(
            _point(*(distance * direction))
        )

    inward = step_until_fails(clear, far, -1e-4, far)
    if inward is None:
        return 0.0
    return bisect_transition(clear, inward.holds, inward.fails, 1e-6).holds


#: Puzzles whose escape needs a turn of more than 45 degrees, 2 mm above the oracle's threshold
#: (found by ``bench/thin_slab_search.py``; the tests and the bench re-check that with the oracle).
TURNING_PUZZLES = (
    PuzzleSpec("T", 0.015, (60.0, 210.0, 300.0)),
    PuzzleSpec("T", 0.020, (120.0, 240.0, 330.0)),
    PuzzleSpec("T", 0.025, (60.0, 210.0, 300.0)),
    PuzzleSpec("U", 0.025, (90.0, 210.0, 300.0)),
    PuzzleSpec("U", 0.025, (90.0, 240.0, 330.0)),
    PuzzleSpec("L", 0.025, (60.0, 180.0, 315.0)),
    PuzzleSpec("L", 0.020, (75.0, 180.0, 315.0)),
)

#: Caged puzzles of the H and the cross, whose escapes turn less than 45 degrees (no H or cross with three discs
#: on rays 15 degrees apart needed more): they complete the bench's ten and the tests' five outlines.
PLAIN_PUZZLES = (
    PuzzleSpec("H", 0.015, (0.0, 90.0, 270.0)),
    PuzzleSpec("H", 0.020, (0.0, 90.0, 270.0)),
    PuzzleSpec("cross", 0.020, (45.0, 135.0, 225.0)),
)
