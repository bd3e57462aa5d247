"""The pictures of the plan-from-image examples, rendered with a known true pose.

Run from the repository root:  python examples/images/make_images.py

Each picture is the object lying on a table, posed by a known planar motion
from the frame its verified cage holds it in (the mesh file's own frame:
``examples/four_pin.yaml`` cage ``hex_nut-roll0`` and
``examples/scissors.yaml`` cage ``parametric-open-2-fingers``), rendered
through the example's camera file by :func:`cageplan.vision.render.render`
(ray casting, Lambert shading, a textured table, blur and noise) from a fixed
seed. The true poses go to ``truth.json`` beside the pictures:

- ``hex_nut.png``: ``objects/hex_nut.stl`` turned 15 degrees about the
  vertical and moved to (20, 10) mm, under ``examples/cameras/nut_top_down.yaml``;
- ``scissors.png``: ``objects/scissors_open.stl`` turned 15 degrees about the
  vertical and moved by (20, 15) mm, under ``examples/cameras/scissors_palm_stereo.yaml``
  (its left camera).

A motion is ``p_world = Rz(yaw) p_mesh + (x, y, 0)``. The pictures are
committed (a plan needs a file to read); this script is how they were made.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

#: name -> (mesh, camera file, x, y, yaw in degrees, seed)
EXAMPLES = {
    "hex_nut": ("objects/hex_nut.stl", "examples/cameras/nut_top_down.yaml", 0.020, 0.010, 15.0, 13),
    "scissors": ("objects/scissors_open.stl", "examples/cameras/scissors_palm_stereo.yaml", 0.020, 0.015, 15.0, 14),
}

#: Sensor noise (8-bit grey levels) and blur (pixels): a sharp, quiet camera, and small PNG files.
NOISE = 0.5
BLUR = 0.6


def true_transform(name: str) -> np.ndarray:
    """(4, 4) float mesh frame -> world of the example's object."""
    from cageplan.geometry.transforms import pose_matrix, rpy_to_matrix

    _, _, x, y, yaw, _ = EXAMPLES[name]
    return pose_matrix([x, y, 0.0], rpy_to_matrix([0.0, 0.0, yaw]))


def paint(name: str, mesh):
    """Grey metal for the nut; metal blades and blue handles (around the handle holes) for the scissors."""
    from cageplan.geometry.silhouette import handle_pair, through_holes, top_view
    from cageplan.vision.render import HandlePaint, UniformPaint

    metal = np.array([0.62, 0.62, 0.65])
    if name != "scissors":
        return UniformPaint(metal)
    holes = through_holes(top_view(mesh.vertices, mesh.faces), min_area=1e-6)
    pair = handle_pair(holes)
    centres = np.array([holes[i].ellipse.center for i in pair])
    radii = np.array([1.9 * holes[i].ellipse.semi_major for i in pair])
    return HandlePaint(np.array([0.70, 0.70, 0.73]), np.array([[0.05, 0.08, 0.35]]), centres, radii)


def render_example(name: str):
    """The example's picture and its truth.

    Returns
    -------
    image : (h, w, 3) uint8
        BGR.
    truth : dict
    """
    from cageplan.geometry.meshes import load_mesh
    from cageplan.vision.camera_file import load_camera
    from cageplan.vision.render import Light, Table, TableTexture, render

    mesh_file, camera_file, x, y, yaw, seed = EXAMPLES[name]
    mesh, _ = load_mesh(ROOT / mesh_file)
    setup = load_camera(ROOT / camera_file)
    transform = true_transform(name)
    rng = np.random.default_rng(seed)
    table = Table(
        colour=np.array([0.30, 0.45, 0.25]), texture=TableTexture.WOOD, contrast=0.08, scale=0.012, z=setup.table_z
    )
    light = Light(direction=np.array([0.4, -0.3, 1.0]), ambient=0.35, diffuse=0.7)
    rendering = render(
        mesh,
        transform,
        setup.camera,
        table=table,
        paint=paint(name, mesh),
        light=light,
        samples=2,
        blur=BLUR,
        noise=NOISE,
        rng=rng,
    )
    truth = {
        "mesh": mesh_file,
        "camera": camera_file,
        "x": x,
        "y": y,
        "yaw_deg": yaw,
        "transform": transform.tolist(),
        "seed": seed,
        "object_pixels": int(rendering.object_mask.sum()),
    }
    return rendering.image, truth


def main() -> None:
    import cv2

    truths = {}
    for name in EXAMPLES:
        image, truth = render_example(name)
        path = HERE / f"{name}.png"
        cv2.imwrite(str(path), image, [cv2.IMWRITE_PNG_COMPRESSION, 9])
        truths[name] = truth
        print(f"{path.relative_to(ROOT)}: {image.shape[1]} x {image.shape[0]}, {path.stat().st_size // 1024} kB")
    (HERE / "truth.json").write_text(json.dumps(truths, indent=2) + "\n")


if __name__ == "__main__":
    main()
