"""Generate the parametric scissors models (scissors paper, open and closed settings).

Run from the repository root:  python objects/make_scissors.py
Uses manifold3d (a dependency) for exact mesh unions.

Model (metres, lying flat on z = 0, pivot at the origin, blades along +x):
- two elliptical ring handles of different size, band thickness 6 mm;
- shanks 7 mm thick joining the handles to a pivot boss 8 mm thick with a
  4 mm screw hole (a third, small through-hole);
- blades 3 mm thick, 100 mm long.
Each half (handle + shank + blade) turns about the pivot by the opening
angle: 0 deg for the closed variant, 12 deg for the open one.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import shapely
import trimesh

HERE = Path(__file__).resolve().parent
BAND, SHANK, BLADE, BOSS = 0.006, 0.007, 0.003, 0.008

#: name -> (centre, outer semi-axes, inner semi-axes) of each handle ring
HANDLES = {
    "upper": ((-0.058, 0.020), (0.021, 0.016), (0.0135, 0.0090)),
    "lower": ((-0.058, -0.020), (0.019, 0.015), (0.0115, 0.0080)),
}


def ellipse(center, axes, count=96):
    t = np.linspace(0, 2 * np.pi, count, endpoint=False)
    return shapely.Polygon(np.column_stack([center[0] + axes[0] * np.cos(t), center[1] + axes[1] * np.sin(t)]))


def prism(polygon, bottom, height):
    mesh = trimesh.creation.extrude_polygon(polygon, height)
    mesh.apply_translation([0, 0, bottom])
    return mesh


def half(name: str, angle_deg: float):
    """One half of the scissors: handle ring, shank to the pivot, blade on the other side."""
    center, outer, inner = HANDLES[name]
    ring = ellipse(center, outer).difference(ellipse(center, inner))
    side = 1.0 if name == "upper" else -1.0
    # the shank runs from the ring's inner-right edge to the pivot; the blade continues past it
    shank = shapely.Polygon(
        [
            (center[0] + 0.6 * outer[0], center[1] - side * 0.010),
            (center[0] + 0.9 * outer[0], center[1] + side * 0.002),
            (0.004, side * 0.003),
            (0.004, -side * 0.004),
        ]
    ).difference(ellipse(center, inner))
    blade = shapely.Polygon([(0.0, side * 0.004), (0.0, -side * 0.007), (0.100, -side * 0.001)])
    parts = [
        prism(ring, 0.0, BAND),
        prism(shank, 0.0, SHANK),
        prism(blade, 0.0, BLADE),
    ]
    mesh = trimesh.boolean.union(parts, engine="manifold")
    mesh.apply_transform(trimesh.transformations.rotation_matrix(np.radians(-side * angle_deg), [0, 0, 1]))
    return mesh


def scissors(opening_deg: float):
    boss = trimesh.creation.cylinder(radius=0.008, height=BOSS, sections=64)
    boss.apply_translation([0, 0, BOSS / 2])
    body = trimesh.boolean.union([half("upper", opening_deg), half("lower", opening_deg), boss], engine="manifold")
    screw = trimesh.creation.cylinder(radius=0.002, height=0.05, sections=32)
    return trimesh.boolean.difference([body, screw], engine="manifold")


def main() -> None:
    from catalog_entries import export_all

    openings = {"scissors_closed": 0.0, "scissors_open": 12.0}
    export_all(
        {name: scissors(angle) for name, angle in openings.items()},
        HERE,
        **{name: {"opening_deg": angle, "band_thickness_m": BAND} for name, angle in openings.items()},
    )


if __name__ == "__main__":
    main()
