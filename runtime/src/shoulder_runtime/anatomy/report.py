"""report.md of shoulder-anatomy: the ROM and moment-arm tables, findings and doubts, in words."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from shoulder_runtime.anatomy.frames import AXES, DIRECTIONS, MOTION_NAMES
from shoulder_runtime.anatomy.moment_arms import GRID_DEG
from shoulder_runtime.anatomy.references import ACKLAND_2008, GONIOMETRY_TOLERANCE_SOURCE, KEY_MUSCLES
from shoulder_runtime.anatomy.rom_verdicts import verdict_cell
from shoulder_runtime.model.report import Side
from shoulder_runtime.anatomy.verdicts import CRITERIA_TEXT

# ----------------------------------------------------------------------------- report text


def _cell(run: dict, limit: float) -> str:
    if run["status"] == "bounded":
        return f"{run['angle_deg']:.1f}"
    if run["status"] == "unbounded":
        return f"unbounded (>{limit:.0f}° at {run['time_s']:.1f} s)"
    return f"no equilibrium ({run['angle_deg']:.0f}° at {run['time_s']:.0f} s)"


def _restraint(run: dict) -> str:
    taut = ", ".join(f"{name} {v['force_n']:.0f} N" for name, v in list(run["taut"].items())[:2]) or "none taut"
    stretched = ", ".join(f"{name} L {v['norm_length']:.2f} {v['force_n']:.0f} N"
                          for name, v in list(run.get("muscles", {}).items())[:2] if v["norm_length"] > 1.0)
    return (f"{taut}; ligament torque {run['ligament_torque_nm']:.2f} (peak {run['peak_ligament_torque_nm']:.2f}), "
            f"muscle {run['muscle_torque_nm']:.2f}" + (f" ({stretched})" if stretched else ""))


def contact_sentence(info: dict) -> str:
    """Which bones the compiled model lets touch (its contact pairs by body), and what that means for the probes."""
    if not info["contact_pairs"]:
        return ("The model declares no contact pairs (`contacts:`), so no bone stops another: adduction does not "
                "end at the chest wall and the bones may pass through each other.")
    listing = ", ".join(f"{row['bodies'][0]} against {row['bodies'][1]} {row['pairs']}" for row in info["contact_bodies"])
    chest = ", so adduction ends at the chest wall" if info["humerus_meets_thorax"] else ""
    return (f"Bone contact acts only through the contact pairs the spec declares (`contacts:`; "
            f"{info['contact_pairs']} pairs in this model: {listing}){chest}; other bones may pass through each other.")


def rom_markdown(rom: dict, sensitivity: dict | None, main: str, other: str | None) -> list[str]:
    runs, limit = rom["runs"], rom["settings"]["limit_deg"]
    torque = rom["settings"]["torque_nm"]
    head = ["joint", "motion (axis, sign)", f"**{main}** guided, {torque:g} N·m",
            "taut ligaments at the stop (force); torques opposing the probe, N·m"]
    if sensitivity is not None:
        head.append(f"{main} guided, {sensitivity['settings']['torque_nm']:g} N·m")
    head += [f"{main} guided, ligaments only", f"{main} free ball: about axis / total"]
    if other:
        head += [f"**{other}** guided", f"{other} free ball"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    guided = runs["guided"]["passive_muscle"][main]
    for joint, per_joint in guided.items():
        for axis in AXES:
            for direction in DIRECTIONS:
                run = per_joint[axis][direction]
                cells = [joint, f"{run['motion']} ({axis}, {'+' if direction == 'positive' else '-'})",
                         _cell(run, limit), _restraint(run)]
                if sensitivity is not None:
                    cells.append(_cell(sensitivity["runs"]["guided"]["passive_muscle"][main][joint][axis][direction], limit))
                lig = runs["guided"].get("ligaments_only", {}).get(main)
                cells.append(_cell(lig[joint][axis][direction], limit) if lig else "-")
                free = runs.get("free", {}).get("passive_muscle", {}).get(main)
                if free:
                    f = free[joint][axis][direction]
                    cells.append(f"{_cell(f, limit)} / total {f['total_deg']:.0f}°" if f["bounded"] else _cell(f, limit))
                else:
                    cells.append("-")
                if other:
                    cells.append(_cell(runs["guided"]["passive_muscle"][other][joint][axis][direction], limit))
                    of = runs.get("free", {}).get("passive_muscle", {}).get(other)
                    cells.append(_cell(of[joint][axis][direction], limit) if of else "-")
                lines.append("| " + " | ".join(cells) + " |")
    return lines


def human_rom_rows(verdicts: list[dict]) -> list[str]:
    """Markdown table of `rom_verdicts.compare`: the model beside each published range, with the verdict."""
    lines = ["| joint | motion | model (guided) | human | compared | verdict | note | source |",
             "|---|---|---|---|---|---|---|---|"]
    for row in verdicts:
        if row["model_deg"] is not None:
            model = f"{row['model_deg']:.1f}" + (" (upward + downward rotation arc)" if row["motion"] == "total" else "")
        else:
            model = "not bounded"
        low, high = row["range_deg"]
        human = f"{low:g}" if low == high else f"{low:g}-{high:g}"
        compared = {"range": f"inside ± {row['tolerance_deg']:g}°", "at_least": f"at least (- {row['tolerance_deg']:g}°)",
                    "context": "shown only"}[row["compare"]] + (", stopped by bone contact" if row.get("stop") == "contact" else "")
        lines.append(f"| {row['joint']} | {row['label']} | {model} | {human}° | {compared} | {verdict_cell(row)} | "
                     f"{row['note']} | {row['source']} |")
    argued = [row for row in verdicts if row["passed"] is False and row["argued"]]
    if argued:
        lines += ["", "Argued exceptions (`rom_verdicts.ARGUED`):", ""]
        lines += [f"* {row['joint']} {row['label']}: {row['argued']}." for row in argued]
    return lines


def comparison_markdown(rows: list[dict], muscles: tuple[str, ...] | None) -> list[str]:
    angles = ACKLAND_2008["angles_deg"]
    head = ["muscle", "axis", "source"] + [f"{a}°" for a in angles] + ["RMS diff"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in rows:
        if muscles is not None and row["muscle"] not in muscles:
            continue
        regions = " / ".join(row["published_regions_mm"])
        lines.append("| " + " | ".join([row["muscle"], row["axis"], "model (GH only)"]
                                       + [f"{v:.1f}" for v in row["model_mm"]] + [""]) + " |")
        if "model_rhythm_mm" in row:
            lines.append("| | | model (2:1 rhythm, humerothoracic angle) | " + " | ".join(f"{v:.1f}" for v in row["model_rhythm_mm"]) + " | |")
        lines.append("| | | Ackland 2008 mean of " + regions + " | "
                     + " | ".join(f"{v:.1f}" for v in row["published_mean_mm"]) + " | |")
        if len(row["published_regions_mm"]) > 1:
            for region, values in row["published_regions_mm"].items():
                lines.append(f"| | | &nbsp;&nbsp;{region} | " + " | ".join(f"{v:.1f}" for v in values) + " | |")
        lines.append("| | | **difference** (model - mean) | " + " | ".join(f"{v:+.1f}" for v in row["difference_mm"])
                     + f" | **{row['rms_difference_mm']:.1f}** |")
    return lines


def write_report(out: Path, info: dict, rom: dict, sensitivity: dict | None, ma: dict, side: Side) -> Path:
    main, other = info["model_name"], info.get("compare_name")
    s = rom["settings"]
    lines = [
        f"# Anatomical analyses of `{info['model']}`",
        "",
        f"Generated by `shoulder-anatomy` in {info['seconds_total']:.1f} s "
        f"(ROM {info['seconds_rom']:.1f} s, moment arms {info['seconds_moment_arms']:.1f} s, "
        f"figures and files {info['seconds_output']:.1f} s). Compared model: `{info.get('compare', '-')}`.",
        "",
        "## Frames and axes",
        "",
        "All axes are in the thorax frame (MoBL: x anterior, y up, z right), mapped to the world through the "
        "thorax body's orientation, and pass through the centre of the joint concerned. Right side:",
        "",
        "| axis | vector (thorax) | GH + / - | SC + / - | AC + / - |",
        "|---|---|---|---|---|",
    ]
    vectors = {"abduction_adduction": "-x", "flexion_extension": "+z", "axial_rotation": "+y"}
    for axis in AXES:
        names = [" / ".join(MOTION_NAMES[k][axis]) for k in ("glenohumeral", "sternoclavicular", "acromioclavicular")]
        lines.append(f"| {axis} | {vectors[axis]} | " + " | ".join(names) + " |")
    lines += [
        "",
        "The left side uses the mirror image (abduction +x, axial rotation -y, flexion +z), so a positive "
        "angle is the same anatomical motion on both sides.",
        "",
        "## 1. Passive range of motion",
        "",
        f"Method (`rom.py`): for each ball joint of side {side.label} in turn, a copy of the model is compiled "
        "with the side's other joints deleted (MjSpec), which welds those bodies to their parents at the reference "
        "keyframe; a girdle joint's probe (sternoclavicular, acromioclavicular) keeps the side's other joints free, "
        "so that the scapula glides on the thorax contact rather than being driven into it. "
        f"Gravity is off. A torque about one axis is ramped from 0 to {s['torque_nm']:g} N·m over "
        f"{s['ramp_s']:g} s and held; the joint is simulated (MuJoCo, model timestep) until its speed stays "
        f"below {s['still_rad_s']:g} rad/s for {s['still_s']:g} s (**bounded**: the angle then is the ROM), "
        f"until the rotation from reference exceeds {s['limit_deg']:g}° (**unbounded**), or for at most "
        f"{s['max_s']:g} s (**no equilibrium**).",
        "",
        "* **guided** (headline): the probed ball joint is replaced by a hinge about the axis (an examiner "
        "guiding the limb in one plane); the angle is the hinge angle.",
        f"* **abducted rotation**: the humerus is first abducted {rom['abducted']['gh_abduction_deg']:g}° at the GH (the "
        "GH share of the clinical tests' 90° of arm abduction, 2:1 rhythm), then guided in internal and external "
        "rotation about its axial-rotation axis carried along; compared with the rotation ranges measured with "
        "the arm abducted.",
        "* **free ball**: the ball joint stays free and gets a pure torque about the axis; it may drift "
        "off-axis, so the rotation about the axis and the total rotation angle are both given.",
        "* Muscles have zero control, so zero activation; MuJoCo's muscle still adds its passive force-length "
        "force (`fpmax` 1.3 here, active once a muscle is longer than its optimal length): condition "
        "`passive_muscle` keeps it (headline), `ligaments only` disables actuators (`mjDSBL_ACTUATION`) so only "
        "the ligament tendon springs, joint damping and bone contact resist. " + contact_sentence(info),
        "",
        "`rom_deg[model][joint][axis][direction]` (guided, passive_muscle; `null` = not bounded) is in "
        "`rom.json` together with every run (status, time, taut ligaments).",
        "",
    ]
    lines += rom_markdown(rom, sensitivity, main, other)
    lines += ["", "### Comparison with human values", "",
              "Pass = the guided angle inside the published range widened by the row's tolerance (clinical "
              f"goniometry: {GONIOMETRY_TOLERANCE_SOURCE}), or at least an in vivo excursion; "
              f"{sum(r['passed'] is True for r in info['rom_verdicts'])} pass, "
              f"{sum(r['passed'] is False for r in info['rom_verdicts'])} fail "
              f"({sum(r['passed'] is False and bool(r['argued']) for r in info['rom_verdicts'])} argued).", ""]
    lines += human_rom_rows(info["rom_verdicts"])
    lines += ["", "### ROM findings", ""] + [f"* {f}" for f in info["rom_findings"]]
    lines += [
        "",
        "## 2. Moment arms",
        "",
        "Method (`moment_arms.py`): the humerus is elevated by rotating the **glenohumeral joint only** "
        "(clavicle and scapula at the reference) about the thorax-frame abduction (-x) or flexion (+z) axis "
        f"through the GH centre, {GRID_DEG[0]:g}-{GRID_DEG[-1]:g}° in {GRID_DEG[1] - GRID_DEG[0]:g}° steps. "
        "Moment arm r = -dL/dθ (positive = abductor / flexor) by central finite differences of the tendon "
        f"length (step {ma['fd_step_rad']:g} rad), checked against MuJoCo's `actuator_moment` projected on the axis "
        f"(r = -moment[GH dofs]·(R_humerus^T R_thorax a)): largest disagreement over every muscle, angle, axis "
        f"and side **{ma['max_fd_vs_moment_m']:.2e} m**. "
        + (f"Left and right agree to {ma['max_left_right_m']:.1e} m (mirror symmetry). "
           if ma["max_left_right_m"] is not None else "The model has one side. ")
        + "A variant with a 2:1 scapulohumeral rhythm (GH 2E/3 about the plane's axis, "
        "SC elevation E/6 and AC upward rotation E/6 about the abduction axis, E = humerothoracic elevation; "
        "moment arm about the GH axis) is in `moment_arms_rhythm.csv` and dashed in the figures.",
        "",
        "![abduction](moment_arms_abduction.png)",
        "",
        "![flexion](moment_arms_flexion.png)",
        "",
        "![key muscles](moment_arms_vs_ackland.png)",
        "",
        "### Comparison with Ackland et al. 2008",
        "",
        f"Published values: {ACKLAND_2008['citation']}. Tendon excursion, 8 cadaver upper extremities, "
        "coronal-plane abduction and sagittal-plane flexion; values read at 10/30/60/90/120° from the "
        f"{ACKLAND_2008['data_source']} (figure readings, ±1 mm). Each model muscle (one path, or the mean of its "
        "strands) is compared with the mean of Ackland's sub-regions (each sub-region listed). We take Ackland's "
        "elevation angle as the humerus relative to the scapula, i.e. comparable with GH-only rotation (an "
        "assumption: see doubts); the rhythm rows show what moving the girdle instead does. Values in mm, "
        "positive = abductor / flexor.",
        "",
        "Key muscles:",
        "",
    ]
    lines += comparison_markdown(ma["comparison"], KEY_MUSCLES)
    lines += ["", "Other muscles:", ""]
    lines += comparison_markdown(ma["comparison"], tuple(r["muscle"] for r in ma["comparison"] if r["muscle"] not in KEY_MUSCLES))
    lines += ["", "### Verdicts against Ackland 2008 and MoBL-ARMS", "",
              f"MoBL-ARMS: {ma['mobl_reference']}; its shoulder chain is held at zero (the girdle at our reference "
              "pose, frames checked equal) and its humerus is elevated about the same GH axes. Merged muscles are "
              f"compared with the mean and range of their MoBL elements. Criteria: {CRITERIA_TEXT}. A failure is "
              "*argued in spec* when the muscle's `source:` gives the reason (\"Ackland flexion: ...\").", ""]
    lines += ma["verdict_table"]
    if ma["scapulothoracic"]["comparison"]:
        lines += ["", "### Scapulothoracic muscles against Seth et al. 2019", "",
                  f"Reference: {ma['scapulothoracic']['reference']}. Seth's element paths (two points and the thorax "
                  "ellipsoid wrap) are placed on our clavicle and scapula in every pose and their lengths computed by "
                  "our own wrap code (anatomy/seth_peer.py). Merged muscles are compared with the mean of their "
                  f"elements. Criteria: {ma['scapulothoracic']['criteria']}.", ""]
        lines += ma["scapulothoracic"]["verdict_table"]
    lines += ["", "### Path discontinuities", ""]
    if ma["jumps"]:
        lines += [f"Grid steps (side {side.label}) where the moment arm changes by more than {ma['jump_mm']:g} mm more "
                  "than over the neighbouring steps: a wrap switching side, a sidesite flipping or a via point "
                  "taking over. Finite differences and actuator_moment agree there too, so these are the "
                  "model's paths, not numerical noise:", "",
                  "| muscle | axis | variant | from | to | change (mm) | neighbouring steps (mm) |",
                  "|---|---|---|---|---|---|---|"]
        lines += [f"| {j['muscle']} | {j['axis']} | {j['variant']} | {j['from_deg']:g}° | {j['to_deg']:g}° | "
                  f"{j['change_mm']:+.1f} | {j['neighbour_change_mm']:+.1f} |" for j in ma["jumps"]]
    else:
        lines.append("None found.")
    lines += ["", "### Moment-arm findings", ""] + [f"* {f}" for f in info["ma_findings"]]
    lines += ["", "## Doubts and limitations", ""] + [f"* {d}" for d in info["doubts"]]
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path


# ----------------------------------------------------------------------------- findings


def rom_findings(rom: dict, main: str, other: str | None) -> list[str]:
    runs = rom["runs"]["guided"]["passive_muscle"]
    out = []
    for model in [main] + ([other] if other else []):
        for joint, per_joint in runs[model].items():
            bounded = [per_joint[a][d]["motion"] for a in AXES for d in DIRECTIONS if per_joint[a][d]["bounded"]]
            free = [per_joint[a][d]["motion"] for a in AXES for d in DIRECTIONS if not per_joint[a][d]["bounded"]]
            out.append(f"`{model}` {joint}: bounded in {len(bounded)}/6 directions"
                       + (f" ({', '.join(bounded)})" if bounded else "")
                       + (f"; not bounded: {', '.join(free)}" if free else "") + ".")
    return out


def ma_findings(rows: list[dict]) -> list[str]:
    out = []
    for row in rows:
        worst = int(np.argmax(np.abs(row["difference_mm"])))
        out.append(f"{row['muscle']} {row['axis']}: RMS difference {row['rms_difference_mm']:.1f} mm, largest "
                   f"{row['difference_mm'][worst]:+.1f} mm at {row['angles_deg'][worst]}°, sign agrees at "
                   f"{row['sign_agreement']}/{len(row['angles_deg'])} angles.")
    return out


def doubts(settings: dict, sensitivity_torque_nm: float | None) -> list[str]:
    """The limits of the analysis, with the probe settings of this run (`settings`: the ROM settings)."""
    sensitivity = (f"the {sensitivity_torque_nm:g} N·m column shows the sensitivity" if sensitivity_torque_nm
                   else "this run has no sensitivity column (--quick): rerun without it to see the sensitivity")
    return [
        "The guided protocol constrains the joint to one axis; the free-ball protocol shows how far the same torque "
        "drives the joint off-axis. Human passive ROM is measured with the examiner guiding the limb, so the guided "
        "numbers are the ones compared, but neither reproduces a clinical end-feel (bony contact and capsule wrap).",
        f"The probe torque ({settings['torque_nm']:g} N·m) sets where a spring-like ligament 'ends' the motion; "
        f"{sensitivity}.",
        "Unbounded directions with ligaments mean that no ligament of the model develops the probe torque about that "
        f"axis before {settings['limit_deg']:g}° (either none is stretched or its moment arm about the axis stays "
        "small / reverses); they are properties of the spec's ligament set, not of this analysis.",
    ] + FIXED_DOUBTS


FIXED_DOUBTS = [
    "Ackland et al.'s angle is taken as humeral elevation relative to the scapula (cadaver preparation); that "
    "their 0° is the model's arm-at-side reference and that their coronal / sagittal planes are the thorax-frame "
    "axes used here is assumed, not checked against the paper's methods text (not retrieved).",
    "The published numbers are readings of digitised figure curves (third-party digitisation), ±1 mm at best.",
    "Moment arms are about thorax-fixed axes at GH-only elevation; the rhythm variant uses a simple fixed 2:1 "
    "split, not a measured scapular kinematics.",
]
