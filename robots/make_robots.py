"""Write the light URDFs of robots/ (primitive collision shapes only).

Run from the repository root:  python robots/make_robots.py

- arm7_gripper.urdf: a 7-DOF arm (z-y-z-y-z-y-z, PA10-like proportions) with a parallel two-finger
  gripper whose cylindrical fingers (4 mm radius, 120 mm) hang below the palm, for the scissors.
- industrial6_fourpin.urdf: a 6-DOF industrial arm (z-y-y-z-y-z) with the four-pin binary gripper:
  pins 1 and 3 slide along the palm's x axis, pins 2 and 4 along its y axis (3 mm radius, 60 mm).
- planar_two_arm.urdf: the whole-arm grasping paper's robot: a spine of two swivel joints and an
  elbow (z-y-z), then two planar 3R arms (joints about a common axis) ending in effector links.
"""

from __future__ import annotations

from pathlib import Path

HERE = Path(__file__).resolve().parent


def link(name, geometry=None, xyz="0 0 0", rpy="0 0 0"):
    if geometry is None:
        return f'  <link name="{name}"/>'
    shape = geometry
    return (
        f'  <link name="{name}">\n'
        f'    <visual><origin xyz="{xyz}" rpy="{rpy}"/><geometry>{shape}</geometry></visual>\n'
        f'    <collision><origin xyz="{xyz}" rpy="{rpy}"/><geometry>{shape}</geometry></collision>\n'
        f"  </link>"
    )


def joint(name, kind, parent, child, xyz, axis="0 0 1", limits=(-3.1, 3.1), velocity=1.5, rpy="0 0 0"):
    text = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/><child link="{child}"/>\n'
    text += f'    <origin xyz="{xyz}" rpy="{rpy}"/>\n'
    if kind != "fixed":
        text += f'    <axis xyz="{axis}"/>\n'
        text += f'    <limit lower="{limits[0]}" upper="{limits[1]}" effort="50" velocity="{velocity}"/>\n'
    return text + "  </joint>"


def cylinder(radius, length):
    return f'<cylinder radius="{radius}" length="{length}"/>'


def box(x, y, z):
    return f'<box size="{x} {y} {z}"/>'


def arm7() -> str:
    parts = [link("base_link", cylinder(0.07, 0.10), xyz="0 0 0.05")]
    lengths = [0.30, 0.25, 0.25, 0.25, 0.20, 0.10, 0.06]
    axes = ["0 0 1", "0 1 0", "0 0 1", "0 1 0", "0 0 1", "0 1 0", "0 0 1"]
    limits = [(-2.9, 2.9), (-2.0, 2.0), (-2.9, 2.9), (-2.6, 2.6), (-2.9, 2.9), (-2.0, 2.0), (-3.0, 3.0)]
    parent, offset = "base_link", 0.10
    for i, (length, axis, limit) in enumerate(zip(lengths, axes, limits), start=1):
        name = f"link{i}"
        radius = 0.055 - 0.004 * i
        parts.append(link(name, cylinder(radius, length * 0.8), xyz=f"0 0 {length * 0.5}"))
        parts.append(joint(f"joint{i}", "revolute", parent, name, f"0 0 {offset}", axis, limit))
        parent, offset = name, length
    parts.append(link("palm", box(0.06, 0.16, 0.02), xyz="0 0 0.01"))
    parts.append(joint("palm_mount", "fixed", parent, "palm", f"0 0 {offset}"))
    for side, sign in (("left", 1), ("right", -1)):
        parts.append(link(f"finger_{side}", cylinder(0.004, 0.12), xyz="0 0 0.08"))
        limits = (0.004, 0.07)
        parts.append(
            joint(f"finger_{side}_joint", "prismatic", "palm", f"finger_{side}", "0 0 0.02", f"0 {sign} 0", limits, 0.1)
        )
        parts.append(link(f"fingertip_{side}"))
        parts.append(joint(f"fingertip_{side}_mount", "fixed", f"finger_{side}", f"fingertip_{side}", "0 0 0.14"))
    return '<?xml version="1.0"?>\n<robot name="arm7_gripper">\n' + "\n".join(parts) + "\n</robot>\n"


def industrial6() -> str:
    parts = [link("base_link", cylinder(0.09, 0.12), xyz="0 0 0.06")]
    chain = [
        ("0 0 1", "0 0 0.12", 0.20, (-3.0, 3.0)),
        ("0 1 0", "0 0 0.20", 0.35, (-2.0, 2.0)),
        ("0 1 0", "0 0 0.35", 0.30, (-2.6, 2.6)),
        ("0 0 1", "0 0 0.30", 0.10, (-3.0, 3.0)),
        ("0 1 0", "0 0 0.10", 0.08, (-2.1, 2.1)),
        ("0 0 1", "0 0 0.08", 0.05, (-3.1, 3.1)),
    ]
    parent = "base_link"
    for i, (axis, xyz, length, limit) in enumerate(chain, start=1):
        name = f"link{i}"
        parts.append(link(name, cylinder(0.06 - 0.007 * i, length * 0.8), xyz=f"0 0 {length / 2}"))
        parts.append(joint(f"joint{i}", "revolute", parent, name, xyz, axis, limit))
        parent = name
    parts.append(link("palm", box(0.10, 0.10, 0.01), xyz="0 0 0.005"))
    parts.append(joint("palm_mount", "fixed", parent, "palm", "0 0 0.05"))
    for k, axis in enumerate(("1 0 0", "0 1 0", "-1 0 0", "0 -1 0"), start=1):
        parts.append(link(f"pin{k}", cylinder(0.003, 0.06), xyz="0 0 0.04"))
        parts.append(joint(f"pin{k}_joint", "prismatic", "palm", f"pin{k}", "0 0 0.01", axis, (0.006, 0.045), 0.05))
    return '<?xml version="1.0"?>\n<robot name="industrial6_fourpin">\n' + "\n".join(parts) + "\n</robot>\n"


def planar_two_arm() -> str:
    parts = [link("base_link", cylinder(0.05, 0.10), xyz="0 0 0.05")]
    spine = [
        ("spine_swivel", "0 0 1", "0 0 0.10", 0.10),
        ("spine_pitch", "0 1 0", "0 0 0.10", 0.25),
        ("spine_twist", "0 0 1", "0 0 0.25", 0.05),
    ]
    parent = "base_link"
    for name, axis, xyz, length in spine:
        child = name.replace("spine_", "spine_link_")
        parts.append(link(child, cylinder(0.04, length * 0.8), xyz=f"0 0 {length / 2}"))
        parts.append(joint(name, "revolute", parent, child, xyz, axis, (-3.0, 3.0)))
        parent = child
    parts.append(link("shoulders", box(0.04, 0.30, 0.04)))
    parts.append(joint("shoulder_mount", "fixed", parent, "shoulders", "0 0 0.07"))
    for side, sign in (("left", 1), ("right", -1)):
        parent, xyz = "shoulders", f"0 {sign * 0.15} 0"
        for k, length in enumerate((0.20, 0.18, 0.10), start=1):
            child = f"{side}_link{k}"
            # a CKbot-like module: the link extends along its x axis, the joints turn about z
            parts.append(link(child, box(length * 0.85, 0.04, 0.04), xyz=f"{length / 2} 0 0"))
            parts.append(joint(f"{side}_joint{k}", "revolute", parent, child, xyz, "0 0 1", (-2.6, 2.6)))
            parent, xyz = child, f"{length} 0 0"
        parts.append(link(f"{side}_effector"))
        parts.append(joint(f"{side}_effector_mount", "fixed", parent, f"{side}_effector", xyz))
    return '<?xml version="1.0"?>\n<robot name="planar_two_arm">\n' + "\n".join(parts) + "\n</robot>\n"


def main() -> None:
    (HERE / "arm7_gripper.urdf").write_text(arm7())
    (HERE / "planar_two_arm.urdf").write_text(planar_two_arm())
    (HERE / "industrial6_fourpin.urdf").write_text(industrial6())


if __name__ == "__main__":
    main()
