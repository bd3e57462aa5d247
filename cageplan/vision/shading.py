"""Which pose explains a picture's shading: a Lambertian surface under an unknown light, fitted per pose.

A silhouette cannot tell a part from its mirror image in the outline: a
piston lying on its side looks the same turned end for end but for its
skirt's 0.5 mm taper (about one pixel). Its shading can: the ring grooves at
the crown end, the wrist-pin bore off the middle, the open skirt.

For a pose hypothesis the mesh is ray-cast through the camera
(``samples x samples`` rays per pixel, embree) to give each pixel's mean
surface normal ``n`` (turned to face the camera, as the renderer lights both
sides). The picture's grey levels ``g`` inside the object (the mask eroded by
:data:`ERODE_PIXELS`, where every ray hits the mesh) are fitted by

    g = a + max(0, n . l)

with the ambient term ``a`` and the light ``l`` (direction times albedo times
intensity) unknown: a linear least-squares fit of ``[1, n]``, refitted
with the pixels that turn away from the fitted light (``n . l <= 0``) given
only the ambient term, :data:`CLAMP_PASSES` times. The light direction
need not be known, so one number per hypothesis compares them under the
same light: the fraction of the grey levels' variance the fit leaves,
:attr:`ShadingFit.unexplained`. The wrong end of a piston leaves its grooves
and its bore where the fitted surface has none.

The fit assumes one albedo over the object and no shadows cast on it; a
picture that breaks them raises both hypotheses' residuals alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .camera import PinholeCamera

#: Pixels peeled off the mask's rim before the fit (the rim mixes table and object and depends on the outline).
ERODE_PIXELS = 2

#: Refits after the first: pixels turned away from the fitted light keep only the ambient term.
CLAMP_PASSES = 2

#: Blur (pixels) of the normal images, about the optics' blur of the pictures.
BLUR_PIXELS = 0.7


@dataclass(frozen=True, eq=False)
class ShadingFit:
    """A pose's Lambertian fit to the picture's grey levels.

    Attributes
    ----------
    unexplained : float
        Residual sum of squares over the total sum of squares about the mean
        (0: the shading is explained; 1: no better than a flat grey).
    light : (3,) float
        Fitted ``l`` (world): light direction times albedo times intensity.
    ambient : float
    pixels : int
        Pixels fitted.
    """

    unexplained: float
    light: np.ndarray
    ambient: float
    pixels: int


def normal_image(mesh, transform, camera: PinholeCamera, window, samples: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Mean surface normals and hit fractions of the pixels of ``window`` (u0, v0, u1, v1).

    Parameters
    ----------
    mesh : trimesh.Trimesh
    transform : (4, 4) float
        Mesh frame -> world.
    camera : PinholeCamera
        Ideal (undistorted).
    window : tuple of int
    samples : int

    Returns
    -------
    normals : (h, w, 3) float
        World normals turned towards the camera, averaged over the pixel's rays that hit (zero where none).
    hits : (h, w) float
        Fraction of the pixel's rays that hit the mesh.
    """
    u0, v0, u1, v1 = window
    offsets = (np.arange(samples) + 0.5) / samples - 0.5
    u = (np.arange(u0, u1)[:, None] + offsets[None, :]).ravel()
    v = (np.arange(v0, v1)[:, None] + offsets[None, :]).ravel()
    uu, vv = np.meshgrid(u, v)
    directions = camera.rays(np.column_stack([uu.ravel(), vv.ravel()]))
    inverse = np.linalg.inv(np.asarray(transform, dtype=np.float64))
    origin = inverse[:3, :3] @ camera.centre + inverse[:3, 3]
    local = directions @ inverse[:3, :3].T
    triangles = mesh.ray.intersects_first(np.tile(origin, (len(local), 1)), local)
    hit = triangles >= 0
    normals = np.zeros((len(local), 3))
    normals[hit] = np.asarray(mesh.face_normals)[triangles[hit]] @ np.asarray(transform)[:3, :3].T
    facing = np.einsum("ij,ij->i", normals, directions)
    normals[facing > 0] *= -1.0  # the side the camera sees
    box = (v1 - v0, samples, u1 - u0, samples)
    return normals.reshape(*box, 3).mean(axis=(1, 3)), hit.reshape(box).mean(axis=(1, 3))


def shading_fit(mesh, transform, camera: PinholeCamera, image: np.ndarray, mask: np.ndarray, samples: int = 2):
    """How well one pose's surface explains the picture's grey levels inside the object.

    Parameters
    ----------
    mesh : trimesh.Trimesh
    transform : (4, 4) float
        Mesh frame -> world of the hypothesis.
    camera : PinholeCamera
        Ideal camera of the (undistorted) picture.
    image : (h, w, 3) or (h, w) uint8
        The undistorted picture.
    mask : (h, w) bool
        The object's pixels.
    samples : int
        Rays per pixel along each axis.

    Returns
    -------
    fit : ShadingFit or None
        ``None`` when fewer than 16 interior pixels are left to fit.
    """
    import cv2

    inner = cv2.erode(mask.astype(np.uint8), np.ones((3, 3), np.uint8), iterations=ERODE_PIXELS).astype(bool)
    rows, cols = np.nonzero(inner)
    if len(rows) < 16:
        return None
    window = (int(cols.min()), int(rows.min()), int(cols.max()) + 1, int(rows.max()) + 1)
    normals, hits = normal_image(mesh, transform, camera, window, samples)
    if BLUR_PIXELS > 0:
        normals = cv2.GaussianBlur(normals, (0, 0), BLUR_PIXELS)
    u0, v0, u1, v1 = window
    used = inner[v0:v1, u0:u1] & (hits >= 1.0)
    if used.sum() < 16:
        return None
    grey = image.astype(np.float64)
    grey = grey.mean(axis=2) if grey.ndim == 3 else grey
    g = grey[v0:v1, u0:u1][used]
    n = normals[used]
    lit = np.ones(len(g), dtype=bool)
    for _ in range(1 + CLAMP_PASSES):
        design = np.column_stack([np.ones(len(g)), n * lit[:, None]])
        coefficients, *_ = np.linalg.lstsq(design, g, rcond=None)
        lit = n @ coefficients[1:] > 0
    residual = g - design @ coefficients
    total = float(np.sum((g - g.mean()) ** 2))
    unexplained = float(np.sum(residual**2) / total) if total > 0 else 0.0
    return ShadingFit(unexplained, coefficients[1:].copy(), float(coefficients[0]), int(used.sum()))


__all__ = ["ShadingFit", "normal_image", "shading_fit"]
