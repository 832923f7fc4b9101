"""report.md's scapulohumeral rhythm section: the model with and without ligaments beside in-vivo data."""

from __future__ import annotations

import math
from typing import Any

from shoulder_runtime.experiments.formatting import missing, p_value

PAPER_CLAIM = "ligaments let clavicle and scapula move naturally (no rhythm measured)"
GH_ST_GOAL = (1.5, 3.0)  # issue 10: in vivo about 2
METRIC_LABELS = {"upward_rotation_deg": "scapular upward rotation", "posterior_tilt_deg": "scapular posterior tilt",
                 "clavicle_elevation_deg": "clavicle elevation", "gh_elevation_deg": "GH elevation",
                 "gh_xzy_axial_rotation_deg": "GH axial rotation (X-Z'-Y'', + internal)"}
SEGMENTS_DEG = ((30, 60), (60, 90), (90, 120))  # HT spans over which the GH share of the elevation is told


def _deg(value: float | None, sd: float | None = None) -> str:
    if missing(value):
        return "not reached"
    return f"{value:.1f}" + ("" if sd is None else f" ± {'n/a' if missing(sd) else f'{sd:.1f}'}")


def _plane_rows(plane: str, m: dict[str, Any]) -> list[str]:
    rows = ["| quantity | paper | in vivo (Ludewig 2009) | with ligaments | without ligaments | Welch p |",
            "|---|---|---|---|---|---|"]
    top = m["max_elevation_deg"]
    rows.append(f"| highest HT elevation reached [deg] (`rhythm.{plane}.max_elevation_deg`) | - | ≥ 120 "
                f"| {_deg(top['with'], top['with_std'])} | {_deg(top['without'], top['without_std'])} "
                f"| {p_value(top['p'])} |")
    ratio = m["gh_st_ratio"]
    rows.append(f"| GH:ST ratio, HT 30° to 120° or the highest reached (`rhythm.{plane}.gh_st_ratio`) "
                f"| {PAPER_CLAIM} | {ratio['in_vivo']:.2f} | {_num(ratio['with'], ratio['with_std'])} "
                f"| {_num(ratio['without'], ratio['without_std'])} | {p_value(ratio['p'])} |")
    for key, label in (("gh_change_deg", "change of GH elevation over the same span"),
                       ("st_change_deg", "change of scapular upward rotation over the same span"),
                       ("gh_axial_change_deg", "change of GH axial rotation (X-Z'-Y'', + internal) over the same span")):
        numbers = m[key]
        rows.append(f"| {label} [deg] (`rhythm.{plane}.{key}`) | - | {numbers['in_vivo']:.1f} "
                    f"| {_deg(numbers['with'], numbers['with_std'])} "
                    f"| {_deg(numbers['without'], numbers['without_std'])} | {p_value(numbers['p'])} |")
    for key, label in METRIC_LABELS.items():
        numbers = m[key]
        for elevation in numbers["in_vivo"]:
            cells = [_deg(numbers[c][elevation], numbers[f"{c}_std"][elevation])
                     + _lock_mark(m, key, c, elevation) for c in ("with", "without")]
            rows.append(f"| {label} at HT {elevation}° [deg] (`rhythm.{plane}.{key}`) | - "
                        f"| {numbers['in_vivo'][elevation]:.1f} | {cells[0]} | {cells[1]} "
                        f"| {p_value(numbers['p'][elevation])} |")
    return rows


def _lock_mark(m: dict[str, Any], key: str, condition: str, elevation: str) -> str:
    """' (gimbal lock: k of n trials)' where k trials read `key` near its sequence's gimbal lock."""
    near = m["near_lock"].get(key, {}).get(condition, {}).get(elevation, 0)
    return f" (gimbal lock: {near} of {m['trials_run']} trials)" if near else ""


def _lock_note(plane: str, m: dict[str, Any]) -> list[str]:
    """What a gimbal-lock mark in the plane's table means, where there is one."""
    flagged = {key for key, conditions in m["near_lock"].items() if key != "margin_deg"
               for counts in conditions.values() if any(counts.values())}
    if not flagged:
        return []
    labels = " and ".join(METRIC_LABELS[key] for key in sorted(flagged))
    return [f"(gimbal lock: k of n trials) marks {labels} read where, or after, the middle angle of its sequence "
            f"came within {m['near_lock']['margin_deg']:g}° of 90° on the way up in k trials.",
            *(LOCK_NOTES[key] for key in sorted(flagged)), ""]


# Per metric that can be read near its sequence's lock (rhythm.LOCKED_BY): what the lock does to it.
LOCK_NOTES = {
    "posterior_tilt_deg": (
        "Scapular posterior tilt: the middle angle is the scapula's upward rotation; there ISB's Y-X'-Z'' nearly "
        "locks, its first and last axes (protraction, posterior tilt) almost coincide, and the two angles trade off "
        "against each other (only their sum is defined), and past it they keep the ~180° they swung through, so "
        "such a value is not a measure of tilt. The upward rotation beside it is the elevation of the scapular "
        "spine axis (TS to AA) above the thorax's transverse plane, at most 90°: a spine that tips over the "
        "vertical reads as less, and so does the ST change of GH:ST."),
    "gh_xzy_axial_rotation_deg": (
        "GH axial rotation: the middle angle of X-Z'-Y'' is the humerus's flexion out of the scapular plane; near "
        "90° its first and last axes (abduction, axial rotation) almost coincide and trade off against each other, "
        "so such a value says little about the humerus's turn about its own axis."),
}


def _num(value: float | None, sd: float | None) -> str:
    if missing(value):
        return "n/a (HT elevation did not reach 45°)"
    return f"{value:.2f} ± {'n/a' if missing(sd) else f'{sd:.2f}'}"


def _goals(plane: str, m: dict[str, Any]) -> list[str]:
    lines = []
    ratio = m["gh_st_ratio"]
    for key in ("with", "without"):
        value = ratio[key]
        verdict = ("cannot be set against" if missing(value) else
                   "inside" if GH_ST_GOAL[0] <= value <= GH_ST_GOAL[1] else "outside")
        lines.append(f"- {plane}, {key} ligaments: GH:ST {_num(value, ratio[key + '_std'])} over "
                     f"{ratio[key + '_n']} of {m['trials_run']} trials is {verdict} the goal "
                     f"{GH_ST_GOAL[0]}-{GH_ST_GOAL[1]} (in vivo {ratio['in_vivo']:.2f}).")
    upward = m["upward_rotation_deg"]
    gaps = {e: upward["with"][e] - upward["in_vivo"][e] for e in ("60", "90", "120")
            if not missing(upward["with"][e])}
    if gaps:
        lines.append(f"- {plane}, with ligaments: scapular upward rotation minus the in-vivo mean at HT "
                     + ", ".join(f"{e}°: {g:+.1f}°" for e, g in gaps.items())
                     + ". The source gives no sd, so \"within ±1 SD\" cannot be judged from it.")
    return lines


def _gh_shares(plane: str, m: dict[str, Any]) -> list[str]:
    """Per condition, the part of each HT span that the mean GH elevation carries (the rest is the girdle's)."""
    gh = m["gh_elevation_deg"]

    def shares(values: dict[str, float | None]) -> str:
        parts = []
        for low, high in SEGMENTS_DEG:
            a, b = values[str(low)], values[str(high)]
            share = "n/a" if missing(a) or missing(b) else f"{100 * (b - a) / (high - low):.0f}%"
            parts.append(f"{low}-{high}°: {share}")
        return ", ".join(parts)

    return [f"- {plane}: share of the humerothoracic elevation carried by GH, with ligaments {shares(gh['with'])}; "
            f"without {shares(gh['without'])}; in vivo {shares(gh['in_vivo'])} (Ludewig's GH angle, see above)."]


def _depth(mm: float | None) -> str:
    return "not measured" if missing(mm) else f"{mm:.1f} mm"


def scapula_contact_lines(conditions: dict[str, dict[str, Any]]) -> list[str]:
    """One line per condition (with / without ligaments) on what holds the scapula on the rib cage, from the
    compiled model's contacts (`rhythm.scapulothoracic`) and the scapula's measured depth in the rib hull."""
    lines = []
    for key, c in conditions.items():
        deepest = c["deepest_scapula_mm"]
        depth = ("the scapula mesh stayed outside the rib hull in these runs" if deepest == 0.0 else
                 f"the scapula mesh reached at most {_depth(deepest)} into the rib hull in these runs")
        depth += " (`rhythm.scapulothoracic`)"
        steer = (f"the side's {c['ligaments']} ligaments and the recruited muscles" if c["ligaments"]
                 else "the recruited muscles (no ligaments in this model)")
        if c["geoms"]:
            against = ", ".join(f"`{g}`" for g in c["against"])
            friction = "frictionless: normal force only" if c["frictionless"] else "with friction"
            lines.append(f"- {key.capitalize()} ligaments (`{c['model']}`): scapulothoracic contact keeps the "
                         f"scapula out of the rib cage: {len(c['geoms'])} contact geoms on `{c['scapula']}` collide "
                         f"with {against} on `{c['thorax']}` ({friction}); {depth}. The contact only pushes (the "
                         "scapula may lift off) and lets the scapula glide without steering it: what presses it on "
                         f"and where it glides is left to {steer}, whereas in vivo the serratus / trapezius force "
                         "couple steers the upward rotation and posterior tilt.")
        else:
            lines.append(f"- {key.capitalize()} ligaments (`{c['model']}`): no scapulothoracic contact: no geom of "
                         f"`{c['scapula']}` can collide with `{c['thorax']}`, so nothing holds the scapula on the rib "
                         f"cage or guides it along it; {depth}, and its posture is whatever {steer} leave.")
    return lines


def _bounds(conditions: dict[str, dict[str, Any]]) -> str:
    """What bounds the girdle's joints in each condition: its ligaments, the muscles, the scapula-rib contact."""
    parts = []
    for key, c in conditions.items():
        holders = ([f"{c['ligaments']} ligaments per side"] if c["ligaments"] else []) + ["the muscles"] + (
            ["the scapulothoracic contact (toward the ribs only)"] if c["geoms"] else [])
        bound = holders[0] if len(holders) == 1 else ", ".join(holders[:-1]) + " and " + holders[-1]
        parts.append(f"{key} ligaments (`{c['model']}`), {bound} bound SC, AC and GH")
    return "; ".join(parts)


def _axes(rotation: list[list[float]]) -> str:
    """'x -> +x, y -> +z, z -> -y' for a world-from-frame rotation, each column as the world axis it lies on
    (to 0.1 deg) or as its components."""
    names = []
    for k, name in enumerate("xyz"):
        column = [row[k] for row in rotation]
        axis = max(range(3), key=lambda i: abs(column[i]))
        names.append(f"{name} -> {'+' if column[axis] > 0 else '-'}{'xyz'[axis]}" if abs(column[axis]) > 0.999998
                     else f"{name} -> ({', '.join(f'{c:.3f}' for c in column)})")
    return ", ".join(names)


def rhythm_section(m: dict[str, Any]) -> list[str]:
    source = m["in_vivo_source"]
    ranges = ", ".join(f"{name} {value:.0f}°" for name, value in m["joint_range_deg"].items())
    limits = (f"- Range limits of the ball joints in the compiled model: {ranges}." if ranges else
              "- The compiled ball joints carry no range limit (the spec's `range_deg` only sets the rotation "
              f"sampled for muscle length ranges): {_bounds(m['scapulothoracic'])}, so the girdle is freer "
              "without ligaments and its path more seed-dependent.")
    lines = ["## 5. Scapulohumeral rhythm", "",
             f"The MPC raises side {m['side']}'s elbow tip along an arc about the shoulder, in the frontal plane "
             f"(abduction) and in the sagittal plane (flexion), from rest to a 180° target in {m['raise_s']:g} s, "
             f"then holds {m['hold_s']:g} s; {m['trials']} trials (seeds) per plane with ligaments (default model) "
             "and without (no-ligaments variant); mean ± sample sd over trials, p: two-sided Welch t-test. Angles "
             "are read on the way up (to the highest humerothoracic elevation), where the elevation first "
             "reaches each value.", "",
             "ISB angles (Wu et al. 2005, J Biomech 38:981) from the body poses: the thorax frame is MoBL's "
             f"(x anterior, y up, z right; in the world at the reference pose: {_axes(m['thorax_in_world'])}), "
             "taken as "
             "the ISB thorax; the clavicle frame runs SC -> AC; the scapula frame is built from the landmarks AA, "
             "TS, AI and the humerus frame from GH and the epicondyles, digitised on the model's meshes "
             "(`anatomy/isb_landmarks.py`); sequences and signs are `anatomy/isb.py`'s (Y-X'-Z'' for clavicle "
             "and scapula against the thorax, Y-X'-Y'' for humerothoracic and glenohumeral elevation, Ludewig's "
             "X-Z'-Y'' for the humerus's axial rotation on the scapula). The "
             "clavicle frame has no third landmark, so its axial rotation is not measured.", "",
             f"In vivo: {source['citation']}; {source['method']}. Numbers: {source['values']}; from "
             f"{source['data_source']}. Signs: {source['sign_conversion']}. Ludewig et al. built the scapular Z axis from "
             "TS to AC rather than to AA (Spartacus `dataset_of_datasets.csv`), so constant offsets of a few degrees "
             "in internal rotation and tilt between their frame and ours are expected; the changes with elevation "
             "compare more directly than the absolute values.", ""]
    for plane in ("abduction", "flexion"):
        if plane in m:
            lines += [f"### {plane.capitalize()}", "", *_plane_rows(plane, m[plane]), "", *_lock_note(plane, m[plane])]
    lines += ["GH:ST is a ratio of two changes: where the scapula barely turns over the span, a trial's ratio "
              "grows without bound, so read it with the two changes beside it.", "", "### Against the goals", ""]
    for plane in ("abduction", "flexion"):
        if plane in m:
            lines += _goals(plane, m[plane]) + _gh_shares(plane, m[plane])
    lines += ["", "### What in the model makes the difference", "", *scapula_contact_lines(m["scapulothoracic"]),
              "- The MPC cost asks only for the elbow-tip position and little activation: any share of GH and ST "
              "motion that puts the tip on target is as good as another, and nothing imposes the rhythm (MoBL "
              "and MyoArm impose it by constraint). Whatever rhythm appears here is what the anatomy and the "
              "cheapest muscle pattern produce, and it varies with the seed.",
              f"- The elbow tip lies {m['tip_off_long_axis_mm']:.1f} mm from the humerus's long axis (reference pose), "
              f"so 30° of axial rotation moves it {2 * m['tip_off_long_axis_mm'] * math.sin(math.radians(15)):.1f} mm: "
              "that is all the tip cost sees of the humerus's turn about its own axis (GH axial rotation above), "
              "which nothing else in the cost asks for. Its change from HT 30° to 120° compares with the in-vivo "
              "column's; the absolute values also carry the constant offset between the two humerus and scapula "
              "frames (a cell read near X-Z'-Y'''s lock is marked, as the tilt's near Y-X'-Z'''s).",
              limits,
              "- Compare the two columns and their p-values before reading a direction into a difference; "
              "the sd of a column is the spread over seeds of one model, not a measurement error.", ""]
    return lines
