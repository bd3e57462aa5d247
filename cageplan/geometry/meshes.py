"""Loading and checking triangle meshes."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import GeometryError

log = logging.getLogger(__name__)

#: File endings trimesh reads as meshes here.
MESH_SUFFIXES = (".stl", ".obj", ".ply", ".off", ".glb", ".gltf", ".3mf")


@dataclass(frozen=True)
class MeshReport:
    """What a mesh check found.

    Attributes
    ----------
    faces : int
    watertight : bool
    degenerate_faces : int
        Faces of (near) zero area, removed on load.
    euler_number : int
    """

    faces: int
    watertight: bool
    degenerate_faces: int
    euler_number: int

    def warnings(self) -> list[str]:
        notes = []
        if not self.watertight:
            notes.append("not watertight: containment checks at the start pose are unreliable")
        if self.degenerate_faces:
            notes.append(f"{self.degenerate_faces} degenerate faces removed")
        return notes


#: A mesh whose thickness (extent along its thinnest principal axis) is at
#: most this fraction of its largest extent is flat. Real thin parts (sheet
#: metal, paper) stay above 1e-4; single-precision rounding of a tilted plane in an
#: STL file stays below 1e-6.
FLAT_FRACTION = 1e-6


def load_mesh(path: Path, scale: float = 1.0):
    """Load a triangle mesh, scaled, with degenerate faces removed.

    Parameters
    ----------
    path : Path
        A mesh file.
    scale : float
        Uniform scale applied to the vertices.

    Returns
    -------
    mesh : trimesh.Trimesh
        ``mesh.vertices`` is (n, 3) float, all finite; ``mesh.faces`` is
        (m, 3) int with no zero-area face.
    report : MeshReport

    Raises
    ------
    GeometryError
        If the path is missing or a directory, the file is unreadable or not
        a mesh, a vertex is NaN or infinite, or the mesh has no area or no
        volume (flat). The message is ``"{path}: <problem>"``.
    """
    import trimesh

    path = Path(path)
    if path.is_dir():
        raise GeometryError(f"{path}: is a directory, expected a mesh file")
    if not path.exists():
        raise GeometryError(f"{path}: mesh file not found")
    if not path.is_file():
        raise GeometryError(f"{path}: not a regular file, expected a mesh file")
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for bad files
        raise GeometryError(f"{path}: not a readable mesh ({type(exc).__name__}: {exc})") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise GeometryError(f"{path}: not a readable mesh (no triangles found)")
    mesh = loaded
    # Before any processing: merging and area filtering turn a NaN vertex
    # into "all faces degenerate", which hides the real problem.
    problem = _non_finite_problem(np.asarray(mesh.vertices), np.asarray(mesh.faces), path.suffix.lower() == ".stl")
    if problem:
        raise GeometryError(f"{path}: {problem}")
    if scale != 1.0:
        with np.errstate(over="ignore", invalid="ignore"):  # an overflow is reported just below
            mesh.apply_scale(scale)
        if not np.isfinite(mesh.vertices).all():
            raise GeometryError(f"{path}: vertex coordinates overflow when scaled by {scale:g}")
    mesh.merge_vertices()
    areas = mesh.area_faces
    keep = areas > 1e-12 * max(float(areas.max()), 1e-300)
    degenerate = int(np.count_nonzero(~keep))
    if degenerate:
        mesh.update_faces(keep)
        mesh.remove_unreferenced_vertices()
    if len(mesh.faces) == 0 or float(mesh.area) == 0.0:
        raise GeometryError(f"{path}: mesh has no area (all {degenerate} faces are degenerate)")
    problem = _flat_problem(np.asarray(mesh.vertices))
    if problem:
        raise GeometryError(f"{path}: {problem}")
    report = MeshReport(
        faces=len(mesh.faces),
        watertight=bool(mesh.is_watertight),
        degenerate_faces=degenerate,
        euler_number=int(mesh.euler_number),
    )
    for note in report.warnings():
        log.warning("%s: %s", path, note)
    return mesh, report


def _coords(values) -> str:
    """``[nan, 0, 0.5]``: short, and the same for -0 and 0."""
    return "[" + ", ".join(f"{v + 0.0:.6g}" for v in values) + "]"


def _non_finite_problem(vertices: np.ndarray, faces: np.ndarray, per_corner: bool) -> str | None:
    """Describe NaN / inf vertices, or None if all are finite.

    Parameters
    ----------
    vertices : (n, 3) float
        As read, before merging.
    faces : (m, 3) int
    per_corner : bool
        The format stores each face's corners separately (STL): one vertex
        then appears once per face using it, so distinct coordinates are
        counted, and the example names a face instead of a vertex index
        the file does not have.
    """
    bad = ~np.isfinite(vertices).all(axis=1)
    if not bad.any():
        return None
    rows = np.nonzero(bad)[0]
    if per_corner:
        # NaN != NaN, so compare the bytes of the rows (NaNs canonicalised)
        canonical = np.where(np.isnan(vertices[rows]), np.nan, vertices[rows])
        count = len({row.tobytes() for row in canonical})
        used = np.nonzero(bad[faces].any(axis=1))[0]
        where = f"e.g. {_coords(vertices[rows[0]])}" + (f" in face {int(used[0])}" if len(used) else "")
    else:
        count = len(rows)
        where = f"e.g. vertex {int(rows[0])} = {_coords(vertices[rows[0]])}"
    noun = "vertex" if count == 1 else "vertices"
    return f"mesh has {count} non-finite {noun} (NaN or inf), {where}"


def _flat_problem(vertices: np.ndarray) -> str | None:
    """Describe a flat (zero-volume) vertex set, or None if it has thickness.

    The thickness is the extent along the thinnest principal axis (PCA): for
    a flat set that axis is the plane's normal whatever the plane's tilt.
    A flat mesh has a degenerate convex hull and no inside, which the hull,
    the probes and the containment checks all need.

    Parameters
    ----------
    vertices : (n, 3) float
        Finite.
    """
    centred = vertices - vertices.mean(axis=0)
    # right singular vectors: principal axes, thickest first
    _, _, axes = np.linalg.svd(centred, full_matrices=False)
    extents = np.ptp(centred @ axes.T, axis=0)
    if len(extents) < 3:  # fewer than three vertices span no volume
        extents = np.pad(extents, (0, 3 - len(extents)))
        axes = np.vstack([axes, np.zeros((3 - len(axes), 3))])
    largest, thickness = float(extents.max()), float(extents[-1])
    if thickness > FLAT_FRACTION * largest:
        return None
    normal = axes[-1] if np.any(axes[-1]) else np.eye(3)[np.argmin(np.ptp(centred, axis=0))]
    normal = normal * np.sign(normal[np.argmax(np.abs(normal))])  # the same sign for (0, 0, 1) and (0, 0, -1)
    direction = "(" + ", ".join(f"{v + 0.0:.3g}" for v in np.round(normal, 3)) + ")"
    return (
        f"mesh is flat (zero volume): its thickness is {thickness:.3g} along {direction}, "
        f"its largest extent {largest:.6g}; expected a solid"
    )
