"""Shoulder joint angles in the ISB conventions (Wu et al. 2005, J Biomech 38:981-992).

API: `isb_angles(rotations, side, lateral)` takes the thorax-from-bone
rotation matrices of one side's clavicle, scapula and humerus (keys
"clavicle", "scapula", "humerus"; any subset, as `Skeleton.bone_rotations`
returns them), the side's label and its lateral sign (`Arm.lateral`: +1
right, -1 left, read from the geometry) and gives named angles in degrees. `COORDINATES` lists every name
with its bones, sequence and the motion a positive value means.

Frames. The thorax frame of the model is MoBL's (Holzbaur et al. 2005):
x anterior, y up, z right. That is the ISB thorax frame (Xt anterior,
Yt superior, Zt right). The MoBL bone frames of the clavicle, scapula
and humerus have the same axes; the default spec rotates no bone below the
thorax, so they are parallel to the thorax frame in the reference pose
(arm hanging). ISB puts its segment axes the same way round (X anterior,
Y superior, Z lateral), so this module uses each MoBL bone frame as the
ISB frame of that segment. ISB builds the segment frames from bony landmarks instead
(clavicle: SC to AC; scapula: AA, TS, AI; humerus: GH centre and the
epicondyles); those differ from the MoBL frames by a constant rotation of
a few degrees per bone, so the angles here are zero in MoBL's neutral
posture (the reference pose) rather than where the landmark frames coincide.

Sequences (ISB's, and one of Ludewig et al.'s), each decomposing the rotation
of the distal frame in the proximal one:

- clavicle in thorax (SC) and scapula in clavicle (AC) or in thorax (ST):
  Y-X'-Z'': protraction about Y, then elevation / upward rotation about
  X', then axial rotation / tilt about Z'';
- humerus in thorax (TH) and humerus in scapula (GH): Y-X'-Y'': plane of
  elevation (0 = abduction in the frontal plane, 90 = forward flexion),
  then elevation about X', then axial rotation about Y''.
- humerus in scapula, also X-Z'-Y'' (`gh_xzy_flexion` its middle angle,
  `gh_xzy_axial_rotation` its last): the sequence Ludewig et al. 2009 report
  GH motion in (abduction about X, flexion about Z', axial rotation about
  Y''), not ISB's; it locks only at 90 deg of GH flexion out of the scapular
  plane, so it gives an axial rotation through the whole raise where Y-X'-Y''
  has none near 0 and 180 deg.

ISB's Y-X'-Y'' has a known quirk: a pure forward flexion (plane 90) reads
an axial rotation of -90, minus the plane of elevation; add the plane of
elevation to the axial rotation for one measured from the hanging arm.
Y-X'-Z'' locks where its middle angle reaches +-90 deg (scapular upward
rotation, clavicle elevation): Y and Z'' then coincide, and near it the first
and last angles trade off, only their sum being defined (experiments.rhythm
flags a tilt read within LOCK_MARGIN_DEG of it).

Signs: ISB uses right-handed rotations, which make elevation of the
clavicle and of the humerus and upward rotation of the scapula negative.
Every name here states the motion its positive value means, so those three
are negated (`sc_elevation` = -beta and so on); the others keep ISB's sign.

Left side (lateral sign -1): the bones of a mirrored side are the mirror
image (z -> -z) of the right ones. Each rotation R is reflected to M R M, M = diag(1, 1, -1),
before decomposition, so a positive angle is the same anatomical motion on
both sides.

Axial rotation since rest. Y-X'-Y'' cannot give the humerus's turn about its
own axis near 0 and 180 deg of elevation (its first and last axes coincide
there, only their sum being defined). `axial_rotation_since_rest` measures it
instead by a swing-twist split (model.rotations.swing_twist) of the humerus's
change of orientation since a rest posture, both in the proximal bone's frame:
the change, written in the humerus's rest frame, is a twist about the humerus's
Y axis (its long axis, elbow to GH centre) followed by the shortest swing that
carries that axis where it now points. The twist is the axial rotation,
positive = internal (right-handed about +Y on a right side, the ISB sign). It
is defined at every elevation but one: a swing of 180 deg, where every half
turn perpendicular to the axis is equally short. Near it an error of e in the
orientation moves the twist by up to e / cos(swing / 2) (3.9 e at 150 deg), so
at a swing of AXIAL_SWING_LIMIT_DEG or more it is NaN (flagged, not read). It
equals the Y-X'-Y'' plane of elevation plus axial rotation when the rest
posture is the decomposition's zero.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from shoulder_runtime.model.rotations import swing_twist

MIRROR = np.diag([1.0, 1.0, -1.0])
# Below this |sin| of the middle angle the first and last axes coincide (gimbal lock).
GIMBAL_SIN = 1e-9
# From this swing of the long axis since rest on, the axial rotation is NaN: an orientation error is amplified more
# than 1 / cos(75 deg) = 3.9 times, the bound experiments.rhythm's LOCK_MARGIN_DEG puts on Y-X'-Z''.
AXIAL_SWING_LIMIT_DEG = 150.0
_LONG_AXIS = np.array([0.0, 1.0, 0.0])  # the humerus's Y


@dataclass(frozen=True)
class Coordinate:
    name: str  # without the side suffix
    proximal: str  # "thorax" or a bone kind
    distal: str  # bone kind
    sequence: str  # "YXZ", "YXY" or "XZY"
    index: int  # 0, 1, 2: which angle of the sequence
    sign: float  # +1 keeps ISB's sign, -1 negates it
    positive: str  # the motion a positive value means


def _joint(prefix: str, proximal: str, distal: str, sequence: str, names: tuple[str, str, str],
           signs: tuple[float, float, float], meaning: tuple[str, str, str]) -> list[Coordinate]:
    return [Coordinate(f"{prefix}_{n}", proximal, distal, sequence, k, s, m)
            for k, (n, s, m) in enumerate(zip(names, signs, meaning))]


_HUMERUS_NAMES = ("plane_of_elevation", "elevation", "axial_rotation")
_HUMERUS_SIGNS = (1.0, -1.0, 1.0)
_HUMERUS_MEANING = ("plane toward forward flexion (0 = abduction plane)", "elevation", "internal rotation")
COORDINATES: tuple[Coordinate, ...] = tuple(
    _joint("sc", "thorax", "clavicle", "YXZ", ("protraction", "elevation", "axial_rotation"), (1.0, -1.0, 1.0),
           ("protraction", "elevation", "posterior (backward) rotation of the clavicle's top"))
    + _joint("ac", "clavicle", "scapula", "YXZ", ("protraction", "upward_rotation", "posterior_tilt"),
             (1.0, -1.0, 1.0), ("protraction (internal rotation)", "upward rotation", "posterior tilt"))
    + _joint("st", "thorax", "scapula", "YXZ", ("protraction", "upward_rotation", "posterior_tilt"),
             (1.0, -1.0, 1.0), ("protraction (internal rotation)", "upward rotation", "posterior tilt"))
    + _joint("gh", "scapula", "humerus", "YXY", _HUMERUS_NAMES, _HUMERUS_SIGNS, _HUMERUS_MEANING)
    + _joint("th", "thorax", "humerus", "YXY", _HUMERUS_NAMES, _HUMERUS_SIGNS, _HUMERUS_MEANING)
    + [Coordinate("gh_xzy_flexion", "scapula", "humerus", "XZY", 1, 1.0, "flexion out of the scapular plane"),
       Coordinate("gh_xzy_axial_rotation", "scapula", "humerus", "XZY", 2, 1.0, "internal rotation")]
)


def tait_bryan_angles(rotation: np.ndarray, first: int, second: int, third: int) -> tuple[float, float, float]:
    """(a, b, c) radians with rotation = R_first(a) R_second(b) R_third(c) about three distinct axes (0 x, 1 y,
    2 z), b in [-pi/2, pi/2]. At the lock (|b| = pi/2) the first and third axes coincide: the turn goes to a."""
    r = rotation
    parity = 1.0 if (first, second, third) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0
    b = math.asin(float(np.clip(parity * r[first, third], -1.0, 1.0)))
    if math.cos(b) < GIMBAL_SIN:
        return math.atan2(parity * r[third, second], r[second, second]), b, 0.0
    return (math.atan2(-parity * r[second, third], r[third, third]), b,
            math.atan2(-parity * r[first, second], r[first, first]))


def yxz_angles(rotation: np.ndarray) -> tuple[float, float, float]:
    """(a, b, c) radians with rotation = Ry(a) Rx(b) Rz(c), b in [-pi/2, pi/2]."""
    return tait_bryan_angles(rotation, 1, 0, 2)


def xzy_angles(rotation: np.ndarray) -> tuple[float, float, float]:
    """(a, b, c) radians with rotation = Rx(a) Rz(b) Ry(c), b in [-pi/2, pi/2]."""
    return tait_bryan_angles(rotation, 0, 2, 1)


def yxy_angles(rotation: np.ndarray) -> tuple[float, float, float]:
    """(a, b, c) radians with rotation = Ry(a) Rx(b) Ry(c), b in [-pi, 0] (ISB: elevation negative)."""
    r = rotation
    b = -math.acos(float(np.clip(r[1, 1], -1.0, 1.0)))
    if -math.sin(b) < GIMBAL_SIN:  # arm along the thorax's vertical: no plane; the turn is axial rotation
        return 0.0, b, math.atan2(r[0, 2], r[0, 0])
    return math.atan2(-r[0, 1], -r[2, 1]), b, math.atan2(-r[1, 0], r[1, 2])


_DECOMPOSE = {"YXZ": yxz_angles, "YXY": yxy_angles, "XZY": xzy_angles}


def coordinate_names(side: str) -> list[str]:
    """Every coordinate name of a side, in COORDINATES order, e.g. 'gh_elevation_r'."""
    return [f"{c.name}_{side}" for c in COORDINATES]


def isb_angles(rotations: Mapping[str, np.ndarray], side: str, lateral: float) -> dict[str, float]:
    """Named angles (degrees, `<name>_<side>`) of every coordinate whose bones are in `rotations`.

    `rotations` maps bone kind -> 3x3 thorax-from-bone rotation; `side` is the
    side's label (names only); `lateral` its lateral sign: -1 for the mirror
    image of a right side (the left one), whose rotations are reflected first.
    """
    mirror = lateral < 0
    frames = {"thorax": np.eye(3)} | {k: np.asarray(v, dtype=float).reshape(3, 3) for k, v in rotations.items()}
    if mirror:
        frames = {k: MIRROR @ v @ MIRROR for k, v in frames.items()}
    cache: dict[tuple[str, str, str], tuple[float, float, float]] = {}
    angles = {}
    for c in COORDINATES:
        if c.proximal not in frames or c.distal not in frames:
            continue
        key = (c.proximal, c.distal, c.sequence)
        if key not in cache:
            cache[key] = _DECOMPOSE[c.sequence](frames[c.proximal].T @ frames[c.distal])
        angles[f"{c.name}_{side}"] = c.sign * math.degrees(cache[key][c.index])
    return angles


def axial_rotation_since_rest(rest: np.ndarray, now: np.ndarray, lateral: float) -> tuple[float, float]:
    """(axial rotation, swing) in degrees of the humerus since `rest`, from two proximal-from-humerus rotations
    (scapula-from-humerus for GH, thorax-from-humerus for TH): the twist about the humerus's long axis, + internal,
    NaN once the swing reaches AXIAL_SWING_LIMIT_DEG, and the angle the long axis swung through (module doc).
    `lateral` is the side's lateral sign: a left side's rotations are reflected first, as in `isb_angles`."""
    rest, now = (np.asarray(r, dtype=float).reshape(3, 3) for r in (rest, now))
    if lateral < 0:
        rest, now = MIRROR @ rest @ MIRROR, MIRROR @ now @ MIRROR
    swing, twist = (math.degrees(a) for a in swing_twist(rest.T @ now, _LONG_AXIS))
    return (twist if swing < AXIAL_SWING_LIMIT_DEG else math.nan), swing
