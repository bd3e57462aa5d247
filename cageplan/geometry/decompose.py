"""Convex decomposition with CoACD, cached by content hash and parameters."""

from __future__ import annotations

import hashlib
import json
import logging
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .shapes import ConvexPiece, Shape

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DecompositionParams:
    """CoACD settings. The defaults are the fast ones measured in docs/architecture.md §10."""

    threshold: float = 0.05
    mcts_iterations: int = 50
    mcts_max_depth: int = 2
    preprocess_resolution: int = 30
    seed: int = 1


@dataclass(frozen=True)
class DecompositionReport:
    """How far the convex pieces are from the mesh.

    Attributes
    ----------
    pieces : int
    max_outside : float
        Largest distance of a piece vertex outside the original mesh surface
        (how much the pieces inflate the mesh), in mesh units.
    volume_ratio : float
        Sum of piece volumes over the mesh volume (> 1: pieces overlap or inflate).
    """

    pieces: int
    max_outside: float
    volume_ratio: float


def cache_dir() -> Path:
    return Path(os.environ.get("CAGEPLAN_CACHE", Path.home() / ".cache" / "cageplan")) / "coacd"


def _key(mesh, params: DecompositionParams) -> str:
    digest = hashlib.sha256()
    digest.update(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes())
    digest.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    digest.update(json.dumps(asdict(params), sort_keys=True).encode())
    return digest.hexdigest()[:32]


def decompose(mesh, params: DecompositionParams | None = None) -> tuple[Shape, DecompositionReport]:
    """Convex pieces of a mesh (CoACD), loaded from the cache when present.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    params : DecompositionParams, optional

    Returns
    -------
    shape : Shape
        ``kind == "convex"``, keeping the original mesh for display.
    report : DecompositionReport
    """
    params = params or DecompositionParams()
    path = cache_dir() / f"{_key(mesh, params)}.npz"
    if path.is_file():
        data = np.load(path)
        count = int(data["count"])
        pieces = [ConvexPiece(data[f"v{i}"], data[f"f{i}"]) for i in range(count)]
        log.info("convex decomposition loaded from cache %s", path)
    else:
        import coacd

        coacd.set_log_level("error")
        parts = coacd.run_coacd(
            coacd.Mesh(np.asarray(mesh.vertices), np.asarray(mesh.faces)),
            threshold=params.threshold,
            mcts_iterations=params.mcts_iterations,
            mcts_max_depth=params.mcts_max_depth,
            preprocess_resolution=params.preprocess_resolution,
            seed=params.seed,
        )
        pieces = [ConvexPiece(np.asarray(v, dtype=np.float64), np.asarray(f, dtype=np.int64)) for v, f in parts]
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {"count": np.array(len(pieces))}
        for i, piece in enumerate(pieces):
            arrays[f"v{i}"], arrays[f"f{i}"] = piece.vertices, piece.faces
        np.savez(path, **arrays)
    report = _report(mesh, pieces)
    log.info(
        "CoACD: %d pieces, max outside %.3g, volume ratio %.3f", report.pieces, report.max_outside, report.volume_ratio
    )
    return Shape(kind="convex", mesh=mesh, pieces=tuple(pieces), source="coacd"), report


def _report(mesh, pieces) -> DecompositionReport:
    import trimesh

    vertices = np.vstack([p.vertices for p in pieces])
    signed = trimesh.proximity.signed_distance(mesh, vertices)  # > 0 inside the mesh
    outside = float(max(0.0, -signed.min()))
    volume = sum(trimesh.Trimesh(p.vertices, p.faces).convex_hull.volume for p in pieces)
    ratio = float(volume / mesh.volume) if mesh.volume > 0 else float("nan")
    return DecompositionReport(pieces=len(pieces), max_outside=outside, volume_ratio=ratio)
