"""Generate the curved-effector test objects (whole-arm grasping paper's shapes) and the catalog.

Run from the repository root:  python objects/make_shapes.py

- tetrahedron.stl: regular, edge 100 mm;
- box.stl: 120 x 80 x 50 mm;
- cone.stl: right circular cone, radius 40 mm, height 100 mm, 32 sections;
- cone_like.stl: cone with an elliptical base (45 x 30 mm) and an off-axis apex, 33 sections;
- pyramid.stl: square pyramid, 120 mm base, 65 mm high (a squat vertex over a wide face, where the
  vertex-face cup bound is not empty);
- spindle.stl: hexagonal bipyramid, 140 mm tip to tip, 20 mm radius (sharp tips for cups);
- rock.stl: rock-like polyhedron, 1280 faces, whose convex hull has the 162 vertices of a perturbed icosphere.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent


def tetrahedron(edge=0.1):
    vertices = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float) * edge / (2 * np.sqrt(2))
    return trimesh.convex.convex_hull(vertices)


def cone_like(a=0.045, b=0.030, height=0.09, apex=(0.012, -0.006), sections=33):
    t = np.linspace(0, 2 * np.pi, sections, endpoint=False)
    base = np.column_stack([a * np.cos(t), b * np.sin(t), np.zeros(sections)])
    return trimesh.convex.convex_hull(np.vstack([base, [[apex[0], apex[1], height]]]))


def pyramid(side=0.12, height=0.065):
    half = side / 2
    base = [[half, half, 0], [half, -half, 0], [-half, -half, 0], [-half, half, 0]]
    return trimesh.convex.convex_hull(np.array(base + [[0, 0, height]]))


def spindle(length=0.14, radius=0.02, sides=6):
    t = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    ring = np.column_stack([radius * np.cos(t), radius * np.sin(t), np.zeros(sides)])
    return trimesh.convex.convex_hull(np.vstack([ring, [[0, 0, length / 2], [0, 0, -length / 2]]]))


def rock(seed=7, size=0.05):
    """An icosphere (162 vertices) perturbed into a rock; one subdivision with dented midpoints."""
    rng = np.random.default_rng(seed)
    sphere = trimesh.creation.icosphere(subdivisions=2)
    # smooth, low-order bumps keep every vertex on the hull; a little noise breaks symmetry
    directions = sphere.vertices
    bumps = sum(0.06 * np.cos(directions @ rng.normal(size=3) * 2.0 + rng.uniform(0, 6.3)) for _ in range(3))
    radial = 1.0 + bumps + 0.004 * rng.standard_normal(len(directions))
    hull_vertices = directions * radial[:, None] * np.array([1.3, 1.0, 0.75]) * size
    coarse = trimesh.convex.convex_hull(hull_vertices)
    assert len(coarse.vertices) == len(hull_vertices), "every perturbed vertex must stay on the hull"
    vertices, faces = trimesh.remesh.subdivide(coarse.vertices, coarse.faces)
    # dent the new midpoints towards the centre so that they stay inside the hull
    new = np.arange(len(coarse.vertices), len(vertices))
    vertices[new] *= 0.97
    return trimesh.Trimesh(vertices, faces, process=True)


def main() -> None:
    box = trimesh.creation.box(extents=[0.12, 0.08, 0.05])
    cone = trimesh.creation.cone(radius=0.04, height=0.1, sections=32)
    meshes = {
        "tetrahedron": tetrahedron(),
        "box": box,
        "cone": cone,
        "cone_like": cone_like(),
        "spindle": spindle(),
        "pyramid": pyramid(),
        "rock": rock(),
    }
    from catalog_entries import export_all

    export_all(meshes, HERE)


if __name__ == "__main__":
    main()
