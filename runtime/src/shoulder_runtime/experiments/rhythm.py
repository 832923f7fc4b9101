"""Scapulohumeral rhythm: girdle angles against humerothoracic elevation, and the GH:ST ratio.

A raise is read on its way up only: from the start to the sample of highest
humerothoracic (HT) elevation. An angle "at" an HT elevation is taken where
the HT elevation first reaches it (linear interpolation between the two
samples around that crossing), so a wobble after reaching it changes nothing.
"""

from __future__ import annotations

import json
import math
from importlib import resources
from typing import Any

import mujoco
import numpy as np

from shoulder_runtime.anatomy import isb, isb_landmarks
from shoulder_runtime.control.metrics import replay
from shoulder_runtime.model.skeleton import Skeleton

ELEVATIONS_DEG = (30, 60, 90, 120)  # where the metrics sample the angles
RATIO_FROM_DEG, RATIO_TO_DEG = 30.0, 120.0  # GH:ST between these HT elevations (or the highest reached)
MIN_RATIO_SPAN_DEG = 15.0  # below this much HT range above 30 deg there is no ratio to speak of
ELEVATION = "th_elevation"  # humerothoracic elevation, the abscissa of every curve
# Angles (anatomy.isb names) read from every raise: the girdle's, the glenohumeral elevation and the humerus's
# axial rotation on the scapula in Ludewig's X-Z'-Y'' (in vivo it rotates externally as the arm rises in flexion).
ANGLES = (ELEVATION, "gh_elevation", "st_upward_rotation", "st_posterior_tilt", "st_protraction", "sc_elevation",
          "sc_protraction", "gh_xzy_flexion", "gh_xzy_axial_rotation")
METRIC_ANGLES = {"upward_rotation_deg": "st_upward_rotation", "posterior_tilt_deg": "st_posterior_tilt",
                 "clavicle_elevation_deg": "sc_elevation", "gh_elevation_deg": "gh_elevation",
                 "gh_xzy_axial_rotation_deg": "gh_xzy_axial_rotation"}
GRID_DEG = np.arange(0.0, 181.0, 5.0)  # HT elevations the mean curves are drawn on
# Y-X'-Z'' (anatomy.isb) locks where its middle angle reaches +-90 deg: Y and Z'' then coincide, and the first and
# last angles trade off against each other (only their sum is defined). Within LOCK_MARGIN_DEG of it a change of the
# bone's orientation moves them 1/cos(middle) times as much (3.9x at 75 deg), so the scapula's protraction and
# posterior tilt read there describe the decomposition, not a tilt; once a raise has come that near, the spine axis
# may have tipped past the vertical and the two keep the ~180 deg they swung through, so they are flagged from
# there on up. X-Z'-Y'' locks alike where GH flexion out of the scapular plane reaches +-90 deg: X and Y'' coincide and
# the humerus's axial rotation trades off against its abduction. Metric -> the middle angle of its sequence.
LOCK_MARGIN_DEG = 15.0
LOCKED_BY = {"posterior_tilt_deg": "st_upward_rotation", "gh_xzy_axial_rotation_deg": "gh_xzy_flexion"}
# Per sequence, its middle angle's curve (ANGLES) -> the curves of the angles that lock with it, which figures leave out.
LOCKED_CURVES = {"st_upward_rotation": ("st_protraction", "st_posterior_tilt"), "gh_xzy_flexion": ("gh_xzy_axial_rotation",)}


def reference() -> dict[str, Any]:
    """Ludewig et al. 2009 means per plane (see the file's citation and sign notes)."""
    text = resources.files("shoulder_runtime.experiments").joinpath("data/ludewig2009_rhythm.json").read_text()
    return json.loads(text)


def angle_series(model: mujoco.MjModel, skeleton: Skeleton, poses: np.ndarray, side: str) -> dict[str, np.ndarray]:
    """ANGLES at each pose (rows of qpos), degrees, from the ISB landmark frames."""
    bodies = isb_landmarks.GirdleBodies.of(skeleton, side)
    angles = replay(model, poses, lambda d: isb_landmarks.girdle_angles(d, bodies))
    return {name: np.array([a[name] for a in angles]) for name in ANGLES}


def tip_off_long_axis_m(skeleton: Skeleton, data: mujoco.MjData, side: str) -> float:
    """How far the side's end effector lies from the humerus's long axis (the GH centre to the epicondyles'
    midpoint, the ISB Y axis) in the pose in `data` (positions must be computed): the tip cost sees an axial
    rotation of the humerus only through this lever."""
    points = isb_landmarks.landmarks(data, isb_landmarks.GirdleBodies.of(skeleton, side))
    tip = skeleton.to_thorax(data, data.site_xpos[skeleton.arms[side].tip_site])
    if skeleton.arms[side].lateral < 0:  # landmarks() mirrors a left side onto a right one
        tip = isb.MIRROR @ tip
    axis = points["GH"] - 0.5 * (points["EL"] + points["EM"])
    axis /= np.linalg.norm(axis)
    offset = tip - points["GH"]
    return float(np.linalg.norm(offset - (offset @ axis) * axis))


def rising(series: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The samples up to and including the highest HT elevation."""
    end = int(np.argmax(series[ELEVATION])) + 1
    return {name: values[:end] for name, values in series.items()}


def at_elevation(elevation: np.ndarray, values: np.ndarray, target_deg: float) -> float:
    """`values` where `elevation` first reaches target_deg; nan if it never does."""
    reached = np.nonzero(elevation >= target_deg)[0]
    if not len(reached):
        return math.nan
    i = int(reached[0])
    if i == 0:
        return float(values[0]) if elevation[0] == target_deg else math.nan
    e0, e1 = elevation[i - 1], elevation[i]
    fraction = (target_deg - e0) / (e1 - e0)
    return float(values[i - 1] + fraction * (values[i] - values[i - 1]))


def span_change(elevation: np.ndarray, values: np.ndarray) -> float:
    """Change of an angle from HT 30 deg to 120 deg (or the highest reached); nan when less than
    MIN_RATIO_SPAN_DEG above 30 deg is reached."""
    top = min(RATIO_TO_DEG, float(elevation.max()))
    if top - RATIO_FROM_DEG < MIN_RATIO_SPAN_DEG:
        return math.nan
    return at_elevation(elevation, values, top) - at_elevation(elevation, values, RATIO_FROM_DEG)


def changes(elevation: np.ndarray, glenohumeral: np.ndarray, upward_rotation: np.ndarray) -> tuple[float, float]:
    """`span_change` of GH elevation and of scapular upward rotation."""
    return span_change(elevation, glenohumeral), span_change(elevation, upward_rotation)


def gh_st_ratio(elevation: np.ndarray, glenohumeral: np.ndarray, upward_rotation: np.ndarray) -> float:
    """GH:ST, the ratio of the two `changes` (nan where they are undefined or ST does not move)."""
    gh, st = changes(elevation, glenohumeral, upward_rotation)
    return float(gh / st) if st != 0 and math.isfinite(st) else math.nan


def near_lock(middle_deg: float) -> bool:
    """Whether a sequence's middle angle lies within LOCK_MARGIN_DEG of the gimbal lock (False where unread)."""
    return math.isfinite(middle_deg) and abs(middle_deg) > 90.0 - LOCK_MARGIN_DEG


def lock_reached(middle_deg: np.ndarray) -> np.ndarray:
    """Per sample of a rising path, the largest |middle angle| so far (what `near_lock` is asked about)."""
    return np.maximum.accumulate(np.abs(middle_deg))


def unlocked_curves(curves: dict[str, np.ndarray], reached_deg: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """`curves` with each LOCKED_CURVES entry's curves blanked (nan) from where the trial's middle angle came near the
    lock (`reached_deg[middle]`: `lock_reached` on the same grid), so a figure's mean of them is taken over the other
    trials."""
    blanked = dict(curves)
    for middle, locked_names in LOCKED_CURVES.items():
        locked = np.array([near_lock(float(v)) for v in reached_deg[middle]], dtype=bool)
        blanked |= {name: np.where(locked, np.nan, curves[name]) for name in locked_names}
    return blanked


def trial_rhythm(series: dict[str, np.ndarray]) -> dict[str, Any]:
    """One raise: highest HT elevation, GH:ST, the metric angles at ELEVATIONS_DEG and every angle on GRID_DEG."""
    up = rising(series)
    elevation = up[ELEVATION]
    return {
        "max_elevation_deg": float(elevation.max()),
        "ratio_to_deg": min(RATIO_TO_DEG, float(elevation.max())),
        "gh_st_ratio": gh_st_ratio(elevation, up["gh_elevation"], up["st_upward_rotation"]),
        **dict(zip(("gh_change_deg", "st_change_deg"), changes(elevation, up["gh_elevation"], up["st_upward_rotation"]))),
        "gh_axial_change_deg": span_change(elevation, up["gh_xzy_axial_rotation"]),
        "at": {key: {str(e): at_elevation(elevation, up[angle], e) for e in ELEVATIONS_DEG}
               for key, angle in METRIC_ANGLES.items()},
        "near_lock": {key: {str(e): near_lock(at_elevation(elevation, lock_reached(up[middle]), e))
                            for e in ELEVATIONS_DEG} for key, middle in LOCKED_BY.items()},
        "curves": unlocked_curves({name: np.array([at_elevation(elevation, up[name], e) for e in GRID_DEG])
                                   for name in ANGLES if name != ELEVATION},
                                  {middle: np.array([at_elevation(elevation, lock_reached(up[middle]), e)
                                                     for e in GRID_DEG]) for middle in LOCKED_CURVES}),
    }


def reference_rhythm(plane: str) -> dict[str, Any]:
    """The same numbers from Ludewig et al.'s mean curves (the GH angle is theirs, see the data file)."""
    data = reference()
    elevation = np.asarray(data["humerothoracic_elevation_deg"], dtype=float)
    curves = {name: np.asarray(values, dtype=float) for name, values in data["planes"][plane].items()}
    return {
        "gh_st_ratio": gh_st_ratio(elevation, curves["gh_elevation"], curves["st_upward_rotation"]),
        **dict(zip(("gh_change_deg", "st_change_deg"), changes(elevation, curves["gh_elevation"],
                                                               curves["st_upward_rotation"]))),
        "gh_axial_change_deg": span_change(elevation, curves["gh_xzy_axial_rotation"]),
        "at": {key: {str(e): at_elevation(elevation, curves[angle], e) for e in ELEVATIONS_DEG}
               for key, angle in METRIC_ANGLES.items()},
        "elevation_deg": elevation,
        "curves": curves,
    }
