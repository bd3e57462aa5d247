"""Least-squares ellipse fitting (Fitzgibbon, Pilu and Fisher's direct method)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import GeometryError


@dataclass(frozen=True)
class Ellipse:
    """A planar ellipse.

    Attributes
    ----------
    center : (2,) float
    semi_major, semi_minor : float
    angle_deg : float
        Direction of the major axis from +x, in (-90, 90].
    """

    center: np.ndarray
    semi_major: float
    semi_minor: float
    angle_deg: float

    def points(self, count: int = 64) -> np.ndarray:
        """(count, 2) points on the ellipse."""
        t = np.linspace(0, 2 * np.pi, count, endpoint=False)
        c, s = np.cos(np.radians(self.angle_deg)), np.sin(np.radians(self.angle_deg))
        local = np.column_stack([self.semi_major * np.cos(t), self.semi_minor * np.sin(t)])
        return local @ np.array([[c, s], [-s, c]]) + self.center


def fit_ellipse(points) -> Ellipse:
    """Fit an ellipse to (n, 2) points by constrained least squares.

    Minimises the algebraic distance subject to ``4ac - b^2 = 1``, which
    guarantees an ellipse (Fitzgibbon et al., 1999, numerically stable form
    of Halir and Flusser).

    Raises
    ------
    GeometryError
        For fewer than 5 points or degenerate (collinear) input.
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 5:
        raise GeometryError(f"ellipse fit needs at least 5 points (n, 2), got shape {pts.shape}")
    offset = pts.mean(axis=0)
    scale = float(np.abs(pts - offset).max()) or 1.0
    x, y = ((pts - offset) / scale).T
    d1 = np.column_stack([x * x, x * y, y * y])
    d2 = np.column_stack([x, y, np.ones_like(x)])
    s1, s2, s3 = d1.T @ d1, d1.T @ d2, d2.T @ d2
    try:
        t = -np.linalg.solve(s3, s2.T)
    except np.linalg.LinAlgError:
        raise GeometryError("ellipse fit failed: points are degenerate (collinear or repeated)") from None
    m = s1 + s2 @ t
    m = np.array([m[2] / 2, -m[1], m[0] / 2])
    eigenvalues, eigenvectors = np.linalg.eig(m)
    eigenvectors = np.real(eigenvectors)
    condition = 4 * eigenvectors[0] * eigenvectors[2] - eigenvectors[1] ** 2
    candidates = np.where(condition > 0)[0]
    if len(candidates) == 0:
        raise GeometryError("ellipse fit failed: no elliptical solution for these points")
    a1 = eigenvectors[:, candidates[0]]
    a, b, c, d, e, f = np.concatenate([a1, t @ a1])
    # centre and axes of a x^2 + b xy + c y^2 + d x + e y + f = 0
    den = b * b - 4 * a * c
    cx = (2 * c * d - b * e) / den
    cy = (2 * a * e - b * d) / den
    value = a * cx * cx + b * cx * cy + c * cy * cy + d * cx + e * cy + f
    eig = np.linalg.eigvalsh(np.array([[a, b / 2], [b / 2, c]]))
    axes = np.sqrt(np.abs(-value / eig))
    semi_major, semi_minor = float(axes.max()), float(axes.min())
    angle = 0.5 * np.degrees(np.arctan2(b, a - c))
    # arctan2 gives the angle of one principal axis: make it the major one
    if abs(a - c) > 1e-15 or abs(b) > 1e-15:
        theta = np.radians(angle)
        along = a * np.cos(theta) ** 2 + b * np.sin(theta) * np.cos(theta) + c * np.sin(theta) ** 2
        if abs(along) > abs(eig).min() + 1e-12 * abs(eig).max():
            angle += 90.0  # the larger quadratic coefficient is the *minor* axis direction
    angle = (angle + 90.0) % 180.0 - 90.0
    if angle <= -90.0:
        angle += 180.0
    center = np.array([cx, cy]) * scale + offset
    return Ellipse(center=center, semi_major=semi_major * scale, semi_minor=semi_minor * scale, angle_deg=float(angle))
