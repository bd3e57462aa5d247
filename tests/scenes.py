"""Analytic test scenes, built directly as Scenes (no config needed)."""

from __future__ import annotations

import numpy as np

from cageplan.geometry.shapes import Shape
from cageplan.geometry.transforms import pose_matrix
from cageplan.scene import Body, Scene

TABLE = Body("table", Shape.primitive("box", extents=[0.4, 0.4, 0.02]), pose_matrix([0, 0, -0.01]))

SPHERE_RADIUS = 0.02
PIN_RADIUS = 0.005
#: Pins at distance s from the centre: neighbours' surfaces are s*sqrt(2) - 2*PIN_RADIUS apart.
SPHERE_PIN_THRESHOLD = (2 * SPHERE_RADIUS + 2 * PIN_RADIUS) / np.sqrt(2)


def four_pins(distance: float, height: float) -> tuple:
    """Vertical pins standing on the table on the x and y axes, ``distance`` from the origin."""
    return tuple(
        Body(
            f"pin{i + 1}",
            Shape.primitive("cylinder", radius=PIN_RADIUS, height=height),
            pose_matrix([distance * np.cos(i * np.pi / 2), distance * np.sin(i * np.pi / 2), 0.5 * height]),
        )
        for i in range(4)
    )


def sphere_four_pins(s: float) -> Scene:
    """A sphere on a table among four vertical pins under a palm."""
    sphere = Body("sphere", Shape.primitive("sphere", radius=SPHERE_RADIUS), pose_matrix([0, 0, SPHERE_RADIUS]))
    pins = four_pins(s, 0.06)
    palm = Body("palm", Shape.primitive("box", extents=[0.2, 0.2, 0.01]), pose_matrix([0, 0, 0.065]))
    return Scene(sphere, pins + (palm,), (TABLE,), s)


TORUS_MAJOR, TORUS_MINOR = 0.04, 0.008
FINGER_RADIUS = 0.004
PALM_HEIGHT = 0.08


def torus_finger(tip_height: float, finger_radius: float = FINGER_RADIUS, palm_height: float = PALM_HEIGHT) -> Scene:
    """A torus lying on a table; a finger through its hole hangs from a palm (underside at ``palm_height``) to
    ``tip_height``. It escapes iff it can pass under the tip: iff ``tip_height`` exceeds the tube diameter."""
    torus = Body(
        "ring",
        Shape.primitive("torus", major_radius=TORUS_MAJOR, minor_radius=TORUS_MINOR),
        pose_matrix([0, 0, TORUS_MINOR]),
    )
    length = palm_height - tip_height
    finger = Body(
        "finger",
        Shape.primitive("cylinder", radius=finger_radius, height=length),
        pose_matrix([0, 0, tip_height + 0.5 * length]),
    )
    palm = Body("palm", Shape.primitive("box", extents=[0.3, 0.3, 0.01]), pose_matrix([0, 0, palm_height + 0.005]))
    return Scene(torus, (finger, palm), (TABLE,), tip_height)


def parallel_plates(s: float) -> Scene:
    """A sphere between two finite parallel plates whose inner faces are ``2 r + s`` apart."""
    sphere = Body("sphere", Shape.primitive("sphere", radius=SPHERE_RADIUS), pose_matrix([0, 0, 0]))
    offset = SPHERE_RADIUS + 0.5 * s + 0.002
    plates = tuple(
        Body(name, Shape.primitive("box", extents=[0.004, 0.08, 0.08]), pose_matrix([sign * offset, 0, 0]))
        for name, sign in (("left", -1), ("right", 1))
    )
    return Scene(sphere, plates, (), s)


def closed_box(wall: float = 0.001, inner: float = 0.06) -> Scene:
    """A sphere inside a closed box of six thin walls: it can never escape."""
    sphere = Body("sphere", Shape.primitive("sphere", radius=SPHERE_RADIUS), pose_matrix([0, 0, 0]))
    half = 0.5 * inner + 0.5 * wall
    walls = []
    for axis in range(3):
        for sign in (-1, 1):
            extents = [inner + 2 * wall] * 3
            extents[axis] = wall
            position = [0.0, 0.0, 0.0]
            position[axis] = sign * half
            walls.append(
                Body(
                    f"wall{axis}{'+' if sign > 0 else '-'}",
                    Shape.primitive("box", extents=extents),
                    pose_matrix(position),
                )
            )
    return Scene(sphere, tuple(walls), (), 0.0)


CUBE_EDGE, CUBE_PALM_GAP = 0.03, 0.01


def cube_among_pins(spare: float) -> Scene:
    """A cube on a table among four pins under a palm, square to the pins.

    Neighbouring pins' surfaces are ``CUBE_EDGE + spare`` apart, so with
    ``0 < spare < (sqrt(2) - 1) CUBE_EDGE`` the cube's face fits a gap but
    its diagonal, which faces the gaps at the start, does not: the cube must
    turn 45 degrees about z to pass. The palm is ``CUBE_PALM_GAP`` above it.
    The probe axes are the ways out between the pins.
    """
    cube = Body("cube", Shape.primitive("box", extents=[CUBE_EDGE] * 3), pose_matrix([0, 0, CUBE_EDGE / 2]))
    pins = four_pins((CUBE_EDGE + spare + 2 * PIN_RADIUS) / np.sqrt(2), 0.04)
    palm = Body(
        "palm", Shape.primitive("box", extents=[0.2, 0.2, 0.01]), pose_matrix([0, 0, CUBE_EDGE + CUBE_PALM_GAP + 0.005])
    )
    between = (np.array([1.0, 1.0, 0.0]) / np.sqrt(2), np.array([1.0, -1.0, 0.0]) / np.sqrt(2))
    return Scene(cube, pins + (palm,), (TABLE,), pins[0].pose[0, 3], probe_axes=between)
