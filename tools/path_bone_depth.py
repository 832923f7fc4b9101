#!/usr/bin/env python3
"""How deep muscle paths run inside the bones over the GH range, not only at the reference pose.

Why: the compiler's bone-crossing check looks at the reference pose; a path can be clear there and cut
through the humeral head or the glenoid neck once the arm is raised or turned (session 11: the first
subscapularis strands were straight lines, their insertions inside their wrap sphere, and ran 10-15 mm
inside the humerus).

The humerus is turned about the GH centre, scapula and clavicle at the reference pose: axial rotation
first (internal +), then flexion or abduction about the thorax axes (anatomy.frames), as
anatomy.moment_arms poses it. In every pose each path (its tendon's wrap points, straight between them)
is sampled, its first and last 3 mm (the attachments) left out, and a sample is inside a bone when its
generalized winding number about that bone's mesh exceeds 1/2 (Jacobson et al. 2013, robust on
imperfect meshes); its depth is its distance to the mesh surface (contact.bone_surface_points' grid).

Printed per muscle actuator and bone: the deepest sample and its pose, and in how many poses the path
runs deeper than --limit.

usage: .venv/bin/python tools/path_bone_depth.py out/shoulder.xml [--muscles a_r b_r ...] [--side r]
"""

from __future__ import annotations

import argparse

import mujoco
import numpy as np
from scipy.spatial import cKDTree

from shoulder_runtime.anatomy.frames import axis_in_thorax
from shoulder_runtime.anatomy.moment_arms import GlenohumeralPoser
from shoulder_runtime.contact import bone_surface_points
from shoulder_runtime.model.report import report_beside

ELEVATIONS_DEG = range(0, 151, 15)
AXIAL_DEG = range(-60, 61, 30)
PLANES = ("flexion_extension", "abduction_adduction")
ATTACHMENT_M = 0.003  # path length left out at each end
SAMPLES_PER_SEGMENT = 60
GRID = 6  # surface grid intervals per triangle edge for the depth (1 gives the triangles' corners)


def winding_numbers(triangles: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Generalized winding number of each point about the triangle soup (Van Oosterom-Strackee solid angles)."""
    a, b, c = (triangles[:, k][None] - points[:, None] for k in range(3))
    la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))

    def dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.einsum("ijk,ijk->ij", x, y)

    numerator = dot(a, np.cross(b, c))
    denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
    return np.abs(np.sum(2 * np.arctan2(numerator, denominator), axis=1) / (4 * np.pi))


def path_samples(data: mujoco.MjData, tendon: int) -> np.ndarray:
    """Points along the tendon's current path, its attachments' ends left out."""
    start, count = data.ten_wrapadr[tendon], data.ten_wrapnum[tendon]
    corners = data.wrap_xpos.reshape(-1, 3)[start:start + count]
    points = np.concatenate([np.linspace(corners[k], corners[k + 1], SAMPLES_PER_SEGMENT) for k in range(count - 1)])
    along = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))]
    return points[(along > ATTACHMENT_M) & (along < along[-1] - ATTACHMENT_M)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("--side", default=None, help="side label (default: the report's first)")
    parser.add_argument("--muscles", nargs="+", default=None, help="actuator names (default: every muscle of the side)")
    parser.add_argument("--limit", type=float, default=0.003, help="depth counted per pose, m (default 0.003)")
    args = parser.parse_args()
    report = report_beside(args.model)
    model = mujoco.MjModel.from_xml_path(args.model)
    label = args.side or report.labels[0]
    poser = GlenohumeralPoser(model, report, label)
    data = poser.data
    muscles = args.muscles or poser.muscles
    tendons = [int(model.actuator_trnid[model.actuator(name).id, 0]) for name in muscles]
    side = report.side(label)
    bones = {kind: model.body(side.bone(kind)).id for kind in ("humerus", "scapula")}
    geometry = {}  # bone -> (its triangles, a tree of its surface grid), both in its own frame at the reference
    for kind, body in bones.items():
        to_bone = data.xmat[body].reshape(3, 3)
        triangles = (bone_surface_points(model, data, body, 1) - data.xpos[body]) @ to_bone
        grid = (bone_surface_points(model, data, body, GRID) - data.xpos[body]) @ to_bone
        geometry[kind] = (triangles.reshape(-1, 3, 3), cKDTree(grid))
    axial = axis_in_thorax("axial_rotation", poser.lateral)
    depths: dict[tuple[str, str], list[tuple[float, str]]] = {(m, k): [] for m in muscles for k in bones}
    for plane in PLANES:
        plane_axis = axis_in_thorax(plane, poser.lateral)
        for elevation in ELEVATIONS_DEG:
            for turn in AXIAL_DEG:
                data.qpos[:] = poser.reference
                poser.rotate("glenohumeral", axial, np.radians(turn))
                poser.rotate("glenohumeral", plane_axis, np.radians(elevation))
                mujoco.mj_fwdPosition(model, data)
                pose = f"{plane.split('_')[0]} {elevation} deg, axial {turn:+d} deg"
                for muscle, tendon in zip(muscles, tendons):
                    samples = path_samples(data, tendon)
                    for kind, body in bones.items():
                        triangles, tree = geometry[kind]
                        local = (samples - data.xpos[body]) @ data.xmat[body].reshape(3, 3)
                        inside = winding_numbers(triangles, local) > 0.5
                        depth = float(tree.query(local[inside])[0].max()) if inside.any() else 0.0
                        depths[(muscle, kind)].append((depth, pose))
    poses = len(PLANES) * len(ELEVATIONS_DEG) * len(AXIAL_DEG)
    print(f"| muscle | bone | deepest (mm) | at | poses deeper than {1000 * args.limit:.0f} mm (of {poses}) |")
    print("|---|---|---|---|---|")
    for (muscle, kind), rows in depths.items():
        deepest, pose = max(rows)
        over = sum(1 for depth, _ in rows if depth > args.limit)
        print(f"| {muscle} | {kind} | {1000 * deepest:.1f} | {pose if deepest > 0 else '-'} | {over} |")


if __name__ == "__main__":
    main()
