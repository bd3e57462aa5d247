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
    report : MeshReport

    Raises
    ------
    GeometryError
        If the file is missing, unreadable, not a mesh, or has no area.
    """
    import trimesh

    path = Path(path)
    if not path.is_file():
        raise GeometryError(f"{path}: mesh file not found")
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for bad files
        raise GeometryError(f"{path}: not a readable mesh ({type(exc).__name__}: {exc})") from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise GeometryError(f"{path}: not a readable mesh (no triangles found)")
    mesh = loaded
    if scale != 1.0:
        mesh.apply_scale(scale)
    mesh.merge_vertices()
    areas = mesh.area_faces
    keep = areas > 1e-12 * max(float(areas.max()), 1e-300)
    degenerate = int(np.count_nonzero(~keep))
    if degenerate:
        mesh.update_faces(keep)
        mesh.remove_unreferenced_vertices()
    if len(mesh.faces) == 0 or float(mesh.area) == 0.0:
        raise GeometryError(f"{path}: mesh has no area (all {degenerate} faces are degenerate)")
    report = MeshReport(
        faces=len(mesh.faces),
        watertight=bool(mesh.is_watertight),
        degenerate_faces=degenerate,
        euler_number=int(mesh.euler_number),
    )
    for note in report.warnings():
        log.warning("%s: %s", path, note)
    return mesh, report
