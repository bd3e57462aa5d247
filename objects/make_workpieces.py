"""Generate the four-pin gripper workpieces (vision-based caging paper) and add them to the catalog.

Run from the repository root:  python objects/make_workpieces.py

All lie on the table (lowest point at z = 0), in metres:
- hex_nut.stl: M10-like nut, 17 mm across flats, 8 mm thick, 5 mm bore; the six corners are
  bevelled, so the hull is a 12-gon prism with 24 vertices, as in the paper;
- piston.stl: crown radius 40 mm with three ring grooves, a skirt tapering to 39.5 mm, pin bosses and
  a hollow inside; 297 sections, so the hull has 594 vertices, as in the paper;
- gear.stl: 20-tooth spur gear, 60 mm tip diameter, 10 mm thick, 8 mm bore;
- bracket.stl: L-shaped angle bracket, 50 x 30 x 30 mm, 5 mm thick.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import shapely
import trimesh

HERE = Path(__file__).resolve().parent


def prism(polygon, height, bottom=0.0):
    mesh = trimesh.creation.extrude_polygon(polygon, height)
    mesh.apply_translation([0, 0, bottom])
    return mesh


def cylinder(radius, height, bottom=0.0, sections=64, axis=None, center=(0, 0)):
    mesh = trimesh.creation.cylinder(radius=radius, height=height, sections=sections)
    if axis == "x":
        mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0, 1, 0]))
        mesh.apply_translation([0, center[0], center[1]])
        return mesh
    mesh.apply_translation([center[0], center[1], bottom + height / 2])
    return mesh


def hex_nut(across_flats=0.017, thickness=0.008, bore=0.005, bevel=0.0015):
    corner = across_flats / np.sqrt(3)  # centre to corner
    angles = np.radians(np.arange(6) * 60.0)
    hexagon = shapely.Polygon(np.column_stack([corner * np.cos(angles), corner * np.sin(angles)]))
    # bevel each corner with a half-plane perpendicular to the corner direction
    for a in angles:
        normal = np.array([np.cos(a), np.sin(a)])
        keep = corner - bevel
        big = 1.0
        tangent = np.array([-normal[1], normal[0]])
        half_plane = shapely.Polygon(
            [
                keep * normal + big * tangent,
                keep * normal - big * tangent,
                (keep - big) * normal - big * tangent,
                (keep - big) * normal + big * tangent,
            ]
        )
        hexagon = hexagon.intersection(half_plane)
    outline = hexagon.difference(shapely.Point(0, 0).buffer(bore, 64))
    return prism(outline, thickness)


def piston(radius=0.04, height=0.07, sections=297):
    # outer body: a slight frustum (skirt 0.5 mm narrower at the bottom), the hull of two rims
    t = np.linspace(0, 2 * np.pi, sections, endpoint=False)
    rims = [
        np.column_stack([r * np.cos(t), r * np.sin(t), np.full(sections, z)])
        for r, z in ((radius - 0.0005, 0.0), (radius, height))
    ]
    body = trimesh.convex.convex_hull(np.vstack(rims))

    def annulus(inner, outer, bottom, height):
        return trimesh.boolean.difference(
            [
                cylinder(outer, height, bottom=bottom, sections=128),
                cylinder(inner, height, bottom=bottom, sections=128),
            ],
            engine="manifold",
        )

    # the ring land is recessed 0.3 mm, so the grooves' edges stay strictly inside the hull
    body = trimesh.boolean.difference([body, annulus(radius - 0.0003, radius + 0.001, 0.055, 0.014)], engine="manifold")
    for z in (0.058, 0.062, 0.066):  # ring grooves
        body = trimesh.boolean.difference([body, annulus(radius - 0.002, radius + 0.001, z, 0.0015)], engine="manifold")
    hollow = cylinder(radius - 0.006, 0.055, bottom=-0.001, sections=96)
    body = trimesh.boolean.difference([body, hollow], engine="manifold")
    bosses = cylinder(0.009, 2 * radius - 0.004, axis="x", center=(0.0, 0.03))
    bore = cylinder(0.005, 2 * radius + 0.01, axis="x", center=(0.0, 0.03))
    body = trimesh.boolean.union([body, bosses], engine="manifold")
    return trimesh.boolean.difference([body, bore], engine="manifold")


def gear(teeth=20, tip=0.03, root=0.026, thickness=0.01, bore=0.004):
    points = []
    for k in range(teeth):
        base = 2 * np.pi * k / teeth
        pitch = 2 * np.pi / teeth
        for fraction, r in ((0.0, root), (0.15, tip), (0.45, tip), (0.6, root)):
            a = base + fraction * pitch
            points.append((r * np.cos(a), r * np.sin(a)))
    outline = shapely.Polygon(points).difference(shapely.Point(0, 0).buffer(bore, 48))
    return prism(outline, thickness)


def bracket(length=0.05, width=0.03, height=0.03, wall=0.005):
    base = trimesh.creation.box(extents=[length, width, wall])
    base.apply_translation([0, 0, wall / 2])
    upright = trimesh.creation.box(extents=[wall, width, height])
    upright.apply_translation([-length / 2 + wall / 2, 0, height / 2])
    return trimesh.boolean.union([base, upright], engine="manifold")


def main() -> None:
    from catalog_entries import export_all

    meshes = {"hex_nut": hex_nut(), "piston": piston(), "gear": gear(), "bracket": bracket()}
    for mesh in meshes.values():
        mesh.apply_translation([0, 0, -mesh.bounds[0, 2]])  # lying on the table
    export_all(meshes, HERE)


if __name__ == "__main__":
    main()
