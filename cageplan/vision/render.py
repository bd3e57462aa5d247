"""Test pictures with ground truth: a mesh on a table, seen through a camera model.

- :func:`render_top_view`: the mesh's exact top-view silhouette (the union of
  its projected triangles) drawn as an orthographic image, white on black.
- :func:`render`: a ray-traced picture through a :class:`PinholeCamera`
  (trimesh's embree ray caster): Lambert shading under one directional light
  plus ambient light, a plain or textured table (:class:`Table`), a uniform
  or decorated object (:class:`UniformPaint`, :class:`HandlePaint`),
  supersampling, Gaussian blur and Gaussian noise. It also returns the
  ground-truth object mask and depth.

Rays are cast only inside the object's projected bounding box (``samples x
samples`` of them per pixel there); the table is an analytic plane seen with
one ray per pixel elsewhere. Measured on this project's 2-core machine (shared,
load about 2), a 640 x 480 picture on a wood-textured table, median of three:

=====================  =========  ============  ==================
mesh                   faces      1 ray/pixel   2 x 2 rays/pixel
=====================  =========  ============  ==================
scissors_open          2 022      0.26 s        0.27 s
hex_nut (0.15 m away)  1 072      0.59 s        0.87 s
piston (0.45 m away)   7 014      0.68 s        1.22 s
=====================  =========  ============  ==================

Most of it is per-pixel table work (ray directions and the texture's value
noise: 0.45 of the nut's 0.51 s under a profiler), not embree. pyrender was
not tried: it is not installed and would add PyOpenGL, pyglet and a headless
EGL or OSMesa context, while embree ray casting was installed and fast enough
for the sets of ``bench/vision.py`` (about 900 pictures).
"""

from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field

import numpy as np

from .camera import PinholeCamera, TopViewCamera


def render_top_view(mesh, pixels_per_metre: float, margin: float = 0.01) -> tuple[np.ndarray, TopViewCamera]:
    """Draw a mesh's exact top-view silhouette: object white (255) on a black table.

    Returns
    -------
    image : (h, w) uint8
    camera : TopViewCamera
    """
    import cv2

    from ..geometry.silhouette import top_view

    silhouette = top_view(mesh.vertices, mesh.faces)
    low, high = np.asarray(mesh.bounds)[:, :2]
    camera = TopViewCamera(float(pixels_per_metre), np.array([low[0] - margin, high[1] + margin]))
    width = int(np.ceil((high[0] - low[0] + 2 * margin) * pixels_per_metre))
    height = int(np.ceil((high[1] - low[1] + 2 * margin) * pixels_per_metre))
    image = np.zeros((height, width), dtype=np.uint8)
    shift = 4  # sub-pixel vertex precision for fillPoly
    for polygon in getattr(silhouette, "geoms", [silhouette]):
        rings = [np.asarray(polygon.exterior.coords)] + [np.asarray(r.coords) for r in polygon.interiors]
        # pixel centres sit at integer coordinates: shift by half a pixel
        pixel_rings = [np.round((camera.to_pixels(r) - 0.5) * (1 << shift)).astype(np.int32) for r in rings]
        cv2.fillPoly(image, [pixel_rings[0]], 255, lineType=cv2.LINE_8, shift=shift)
        for hole in pixel_rings[1:]:
            cv2.fillPoly(image, [hole], 0, lineType=cv2.LINE_8, shift=shift)
    return image, camera


# --------------------------------------------------------------------------
# Looks: table, paint, light
# --------------------------------------------------------------------------
class TableTexture(enum.Enum):
    """Pattern of the table top."""

    PLAIN = "plain"
    WOOD = "wood"  #: sinuous grain
    CHECKER = "checker"  #: squares of side ``scale``
    SPECKLE = "speckle"  #: smooth value noise of period ``scale``


def _cell_noise(ix, iy, seed: int) -> np.ndarray:
    """Deterministic pseudo-random values in [0, 1) for integer lattice points (a hash, no state)."""
    value = np.sin(ix * 12.9898 + iy * 78.233 + seed * 37.719) * 43758.5453
    return value - np.floor(value)


def value_noise(x, y, period: float, seed: int) -> np.ndarray:
    """Smooth noise in [-1, 1] at (n,) points: lattice values of spacing ``period``, smoothstep-interpolated."""
    u, v = np.asarray(x) / period, np.asarray(y) / period
    iu, iv = np.floor(u), np.floor(v)
    fu, fv = u - iu, v - iv
    su, sv = fu * fu * (3 - 2 * fu), fv * fv * (3 - 2 * fv)
    corners = [_cell_noise(iu + a, iv + b, seed) for a, b in ((0, 0), (1, 0), (0, 1), (1, 1))]
    top = corners[0] * (1 - su) + corners[1] * su
    bottom = corners[2] * (1 - su) + corners[3] * su
    return 2.0 * (top * (1 - sv) + bottom * sv) - 1.0


@dataclass(frozen=True, eq=False)
class Table:
    """The table top: the plane ``z`` with a colour and an optional texture.

    Attributes
    ----------
    colour : (3,) float
        Linear RGB albedo in [0, 1].
    texture : TableTexture
    contrast : float
        Relative amplitude of the texture (0: plain).
    scale : float
        Texture period in metres.
    z : float
        Height of the table top.
    seed : int
    """

    colour: np.ndarray = field(default_factory=lambda: np.array([0.55, 0.62, 0.45]))
    texture: TableTexture = TableTexture.PLAIN
    contrast: float = 0.0
    scale: float = 0.01
    z: float = 0.0
    seed: int = 0

    def albedo(self, xy) -> np.ndarray:
        """(n, 2) table points -> (n, 3) RGB albedo."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        x, y = xy[:, 0], xy[:, 1]
        if self.texture is TableTexture.PLAIN or self.contrast == 0.0:
            pattern = np.zeros(len(xy))
        elif self.texture is TableTexture.WOOD:
            bend = 2.0 * np.sin(2 * np.pi * x / (9.0 * self.scale)) + value_noise(x, y, 3 * self.scale, self.seed)
            pattern = 0.7 * np.sin(2 * np.pi * y / self.scale + bend) + 0.3 * value_noise(
                x, y, 0.5 * self.scale, self.seed + 1
            )
        elif self.texture is TableTexture.CHECKER:
            pattern = np.where((np.floor(x / self.scale) + np.floor(y / self.scale)) % 2 == 0, 1.0, -1.0)
        else:
            pattern = value_noise(x, y, self.scale, self.seed)
        return np.clip(self.colour[None, :] * (1.0 + self.contrast * pattern[:, None]), 0.0, 1.0)


@dataclass(frozen=True, eq=False)
class UniformPaint:
    """One colour all over the object (linear RGB in [0, 1])."""

    colour: np.ndarray = field(default_factory=lambda: np.array([0.6, 0.6, 0.62]))

    def albedo(self, points) -> np.ndarray:
        """(n, 3) object-frame points -> (n, 3) RGB."""
        return np.tile(np.asarray(self.colour, dtype=np.float64), (len(points), 1))


@dataclass(frozen=True, eq=False)
class HandlePaint:
    """Metal blades and painted handles; several handle colours make decorated stripes.

    A point belongs to handle ``k`` when its top-view distance to
    ``centres[k]`` (object frame) is below ``radii[k]``.

    Attributes
    ----------
    blade : (3,) float
        Colour outside the handles.
    handle : (m, 3) float
        One colour: plain handles. Several: stripes of width ``stripe``
        across the handles at ``angle_deg``, cycling through the colours.
    centres : (k, 2) float
    radii : (k,) float
    stripe : float
    angle_deg : float
    speckle : float
        Relative amplitude of a fine value-noise texture on the handles.
    seed : int
    """

    blade: np.ndarray
    handle: np.ndarray
    centres: np.ndarray
    radii: np.ndarray
    stripe: float = 0.004
    angle_deg: float = 30.0
    speckle: float = 0.0
    seed: int = 0

    @property
    def decorated(self) -> bool:
        return len(np.atleast_2d(self.handle)) > 1 or self.speckle > 0

    def in_handles(self, points) -> np.ndarray:
        """(n,) bool: the points that are on a handle."""
        xy = np.asarray(points, dtype=np.float64)[:, :2]
        distance = np.linalg.norm(xy[:, None, :] - np.asarray(self.centres)[None, :, :], axis=2)
        return (distance < np.asarray(self.radii)[None, :]).any(axis=1)

    def albedo(self, points) -> np.ndarray:
        points = np.asarray(points, dtype=np.float64)
        colours = np.tile(np.asarray(self.blade, dtype=np.float64), (len(points), 1))
        on = self.in_handles(points)
        if not on.any():
            return colours
        palette = np.atleast_2d(np.asarray(self.handle, dtype=np.float64))
        xy = points[on, :2]
        theta = np.radians(self.angle_deg)
        along = xy[:, 0] * np.cos(theta) + xy[:, 1] * np.sin(theta)
        index = np.floor(along / self.stripe).astype(np.int64) % len(palette)
        paint = palette[index]
        if self.speckle > 0:
            paint = (
                paint * (1.0 + self.speckle * value_noise(xy[:, 0], xy[:, 1], 0.4 * self.stripe, self.seed))[:, None]
            )
        colours[on] = np.clip(paint, 0.0, 1.0)
        return colours


@dataclass(frozen=True, eq=False)
class Light:
    """A directional light plus ambient light.

    Attributes
    ----------
    direction : (3,) float
        Towards the light (world), any length.
    ambient, diffuse : float
        Radiance = albedo * (ambient + diffuse * max(0, n . l)).
    """

    direction: np.ndarray = field(default_factory=lambda: np.array([0.3, 0.2, 1.0]))
    ambient: float = 0.35
    diffuse: float = 0.7

    def unit(self) -> np.ndarray:
        d = np.asarray(self.direction, dtype=np.float64)
        return d / np.linalg.norm(d)


def random_light(rng, elevation_deg=(35.0, 80.0)) -> Light:
    """A light from a random azimuth at a random elevation (degrees above the table)."""
    azimuth = rng.uniform(0, 2 * np.pi)
    elevation = np.radians(rng.uniform(*elevation_deg))
    direction = np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    return Light(direction=direction, ambient=float(rng.uniform(0.25, 0.45)), diffuse=float(rng.uniform(0.55, 0.8)))


# --------------------------------------------------------------------------
# The ray tracer
# --------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Rendering:
    """A rendered picture and its ground truth.

    Attributes
    ----------
    image : (h, w, 3) uint8
        BGR (OpenCV's order), after blur and noise.
    coverage : (h, w) float
        Fraction of each pixel's samples that hit the object.
    depth : (h, w) float
        Mean depth (along the optical axis) of what each pixel's samples see.
    seconds : float
        Wall time of the rendering.
    """

    image: np.ndarray
    coverage: np.ndarray
    depth: np.ndarray
    seconds: float

    @property
    def object_mask(self) -> np.ndarray:
        """(h, w) bool: pixels at least half covered by the object."""
        return self.coverage >= 0.5


def _object_window(mesh, pose, camera: PinholeCamera, pad: int = 2):
    """Pixel box (u0, v0, u1, v1) that contains the posed mesh's projection, or the whole image."""
    width, height = camera.image_size
    corners = np.array([[x, y, z] for x in mesh.bounds[:, 0] for y in mesh.bounds[:, 1] for z in mesh.bounds[:, 2]])
    world = corners @ pose[:3, :3].T + pose[:3, 3]
    if np.any(camera.depth(world) <= 0) or camera.distorted:
        # behind the camera, or a distorted lens (a box's projection need not bound its content): everything
        return 0, 0, width, height
    pixels = camera.project(world)
    u0, v0 = np.floor(pixels.min(axis=0)).astype(int) - pad
    u1, v1 = np.ceil(pixels.max(axis=0)).astype(int) + pad + 1
    return max(0, u0), max(0, v0), min(width, u1), min(height, v1)


def _trace_table(camera: PinholeCamera, points, table: Table, light: Light, distances: bool = False):
    """Radiance and depth of the table plane along the rays of (n, 2) pixel points.

    Rays that miss the plane (looking up) see black at infinite depth.

    Returns
    -------
    radiance : (n, 3) float
    depth or distance : (n,) float
        Depth along the optical axis; with ``distances``, the distance along
        each ray, and the (n, 3) ray directions as a third value.
    """
    directions = camera.rays(points)
    origin = camera.centre
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (table.z - origin[2]) / directions[:, 2]
    sees = np.isfinite(t) & (t > 0)
    t = np.where(sees, t, np.inf)
    radiance = np.zeros((len(points), 3))
    xy = origin[:2] + np.where(sees, t, 0.0)[:, None] * directions[:, :2]
    shade = light.ambient + light.diffuse * max(0.0, float(light.unit()[2]))
    radiance[sees] = table.albedo(xy[sees]) * shade
    if distances:
        return radiance, t, directions
    return radiance, t * (directions @ camera.rotation[:, 2])


def render(
    mesh,
    pose,
    camera: PinholeCamera,
    *,
    table: Table | None = None,
    paint=None,
    light: Light | None = None,
    samples: int = 1,
    blur: float = 0.0,
    noise: float = 0.0,
    rng=None,
) -> Rendering:
    """Ray-trace a mesh lying on a table as the camera sees it.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        In its own frame.
    pose : (4, 4) float
        Object frame -> world.
    camera : PinholeCamera
        Its distortion is applied (each pixel's ray is undistorted).
    table : Table, optional
    paint : UniformPaint or HandlePaint, optional
        Albedo of the object's points (object frame).
    light : Light, optional
    samples : int
        ``samples x samples`` rays per pixel (anti-aliasing).
    blur : float
        Gaussian blur sigma in pixels (the optics), applied before the noise.
    noise : float
        Gaussian noise sigma in 8-bit grey levels (the sensor).
    rng : numpy.random.Generator, optional
        For the noise (default: seed 0).

    Returns
    -------
    rendering : Rendering
    """
    import cv2

    began = time.perf_counter()
    table = table or Table()
    paint = paint or UniformPaint()
    light = light or Light()
    rng = rng if rng is not None else np.random.default_rng(0)
    pose = np.asarray(pose, dtype=np.float64)
    width, height = camera.image_size

    # Outside the object's window one ray per pixel sees the (smooth) table;
    # inside it, samples x samples rays see the table or the object.
    rgb, depth = _trace_table(camera, camera.pixel_grid(1), table, light)
    rgb, depth = rgb.reshape(height, width, 3), depth.reshape(height, width)
    coverage = np.zeros((height, width))
    u0, v0, u1, v1 = _object_window(mesh, pose, camera)
    if u1 > u0 and v1 > v0:
        offsets = (np.arange(samples) + 0.5) / samples - 0.5
        u = (np.arange(u0, u1)[:, None] + offsets[None, :]).ravel()
        v = (np.arange(v0, v1)[:, None] + offsets[None, :]).ravel()
        uu, vv = np.meshgrid(u, v)
        points = np.column_stack([uu.ravel(), vv.ravel()])
        radiance, t_hit, directions = _trace_table(camera, points, table, light, distances=True)
        hit_object = np.zeros(len(points), dtype=bool)
        inverse = np.linalg.inv(pose)
        origin = camera.centre
        local_origin = inverse[:3, :3] @ origin + inverse[:3, 3]
        local_dirs = directions @ inverse[:3, :3].T
        triangles, rays, locations = mesh.ray.intersects_id(
            np.tile(local_origin, (len(points), 1)), local_dirs, multiple_hits=False, return_locations=True
        )
        if len(rays):
            distance = np.einsum("ij,ij->i", locations - local_origin, local_dirs[rays])
            nearer = distance < t_hit[rays]
            triangles, rays, locations, distance = triangles[nearer], rays[nearer], locations[nearer], distance[nearer]
            normals = mesh.face_normals[triangles] @ pose[:3, :3].T
            facing = np.einsum("ij,ij->i", normals, directions[rays])
            normals[facing > 0] *= -1.0  # two-sided: light the side the camera sees
            shade = light.ambient + light.diffuse * np.clip(normals @ light.unit(), 0.0, None)
            radiance[rays] = paint.albedo(locations) * shade[:, None]
            hit_object[rays] = True
            t_hit[rays] = distance
        depth_samples = t_hit * (directions @ camera.rotation[:, 2])
        box = (v1 - v0, samples, u1 - u0, samples)
        rgb[v0:v1, u0:u1] = radiance.reshape(*box, 3).mean(axis=(1, 3))
        coverage[v0:v1, u0:u1] = hit_object.reshape(box).mean(axis=(1, 3))
        depth[v0:v1, u0:u1] = depth_samples.reshape(box).mean(axis=(1, 3))
    image = np.clip(rgb, 0.0, 1.0) * 255.0
    if blur > 0:
        image = cv2.GaussianBlur(image, (0, 0), blur)
    if noise > 0:
        image = image + rng.normal(0.0, noise, image.shape)
    image = np.clip(np.round(image), 0, 255).astype(np.uint8)[:, :, ::-1].copy()  # RGB -> BGR
    return Rendering(image=image, coverage=coverage, depth=depth, seconds=time.perf_counter() - began)
