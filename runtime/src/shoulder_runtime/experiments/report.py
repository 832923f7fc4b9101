"""report.md: every experiment's numbers beside the paper's, and every figure."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from shoulder_runtime.anatomy import isb
from shoulder_runtime.experiments import rhythm
from shoulder_runtime.experiments.formatting import missing, p_value, spread
from shoulder_runtime.experiments.rhythm_report import rhythm_section

# What the paper reports (Sections 5.1-5.3); most of it is qualitative.
PAPER_TEXT = {
    "tracking": "the elbow tip follows a manually moved target (no error reported)",
    "rom": {"abduction": "about 180", "flexion": "about 180", "extension": "about 50"},
    "ligaments_distance": "scapula closer to the spine without ligaments",
    "ligaments_oscillation": "clavicle and scapula angles more oscillatory without ligaments",
    "max_force": "averaged Fmax gives larger tension ratios, over 1 for serratus anterior and levator scapulae",
    "max_force_scapula": "scapula farther from the spine with averaged Fmax",
}

# The clavicle's retraction from rest to full elevation, for the ROM posture table.
IN_VIVO_RETRACTION = (
    "30.6 deg from rest to full coronal abduction (open MRI, 14 shoulders: Sahara W, Sugamoto K, Murai M, "
    "Yoshikawa H (2007) J Orthop Res 25(9):1243-1249) and 15-29 deg at the maximum of elevation in three planes "
    "(surface sensors, 30 asymptomatic subjects: Ludewig PM, Behrens SA, Meyer SM, Spoden SM, Wilson LA (2004) "
    "J Orthop Sports Phys Ther 34(3):140-149)"
)


def _cm(metres: float | None) -> str:
    """Centimetres, or n/a where a run was too short to give the number (NaN / None)."""
    return f"{100 * metres:.2f} cm" if metres is not None and math.isfinite(metres) else "n/a (run too short)"


def _table(rows: list[tuple[str, str, str]]) -> list[str]:
    return ["| quantity | paper | ours |", "|---|---|---|", *(f"| {a} | {b} | {c} |" for a, b, c in rows), ""]


def _tracking(m: dict[str, Any]) -> list[str]:
    static, raised = m["static"], m["semicircle"]
    return ["## 1. Tracking", "", f"Moving side {m['side']}; RMS is taken after the first 0.3 s.", "", *_table([
        ("semicircle RMS error (`tracking.rms_error_m`)", "-", _cm(m["rms_error_m"])),
        ("semicircle final error (`tracking.final_error_m`)", "-", _cm(m["final_error_m"])),
        ("static target RMS / final error", PAPER_TEXT["tracking"],
         f"{_cm(static['rms_error_m'])} / {_cm(static['final_error_m'])}"),
        ("realtime factor (`tracking.realtime_factor`, plan + step, this machine)", "online in MJPC",
         f"{m['realtime_factor']:.2f}"),
        ("CPU seconds per simulated second, semicircle (other load does not change it; < 2 cores: realtime "
         "within reach)", "-", f"{raised['cpu_s_per_simulated_s']:.2f}"),
    ])]


def _rom_cell(m: dict[str, Any], direction: str) -> str:
    """mean ± sd (range) over the trials of one direction's ROM."""
    trials = [t for t in m[f"{direction}_trials"] if not missing(t)]
    span = f" ({min(trials):.1f}-{max(trials):.1f})" if trials else ""
    return spread(m[direction], m[f"{direction}_std"], digits=1, unit=" deg") + span


def _rom(m: dict[str, Any]) -> list[str]:
    protocols = [p for p in m if isinstance(m[p], dict) and "stages" in m[p]]
    directions = [d for d in PAPER_TEXT["rom"] if all(d in m[p] for p in protocols)]
    judged = m["judged_on"]
    header = ["| direction | paper | " + " | ".join(f"`{p}` targets (`rom_deg.{p}.<direction>`)"
                                                  + (" **(judged)**" if p == judged else "") for p in protocols) + " |",
              "|---|---|" + "---|" * len(protocols)]
    rows = [f"| {d} | {PAPER_TEXT['rom'][d]} deg | " + " | ".join(_rom_cell(m[p], d) for p in protocols) + " |"
            for d in directions]
    lines = ["## 2. Range of motion", "",
             f"Humeral elevation (humerus axis against the thorax's downward axis) after settling, side {m['side']}, "
             f"mean ± sd (range) over {m['trials']} trials (seeds) per direction and protocol; the stage tables, "
             "postures and figures are the first trial's. "
             f"Each target is held {m['hold_s']:g} s and the last, the end of the range, {m['final_hold_s']:g} s (the "
             f"settled elevation is the mean over the last {100 * m['settled_share']:.0f} % of a stage's hold, a "
             "trial's ROM its highest stage), "
             "with two ways to place a stage's target:", "",
             *(f"- `{p}`: {m[p]['target']}" for p in protocols), "",
             *header, *rows, "",
             f"The issue's goal is judged on the `{judged}` targets: {m['judged_because']}. Either number is the "
             "arm's direction alone: with shoulder-relative targets the tip-distance cost no longer depends on where "
             "the girdle puts the GH centre, so how it got there (the scapulohumeral rhythm) is in each protocol's "
             "posture table below and the rhythm section, not in the ROM.", ""]
    for p in protocols:
        lines += _rom_protocol(p, m[p])
    return lines + [f"In vivo the clavicle retracts {IN_VIVO_RETRACTION}.", ""]


AXIAL_NOTE = (
    "GH axial rotation since rest: the humerus's turn about its own long axis on the scapula since the run's start "
    "(the reference keyframe), + internal, from a swing-twist split of its change of orientation (`anatomy/isb.py`), not "
    "ISB's Y-X'-Y'' angle, which has no axial rotation of its own near 0 and 180 deg of elevation. It is n/a where "
    f"the long axis swung {isb.AXIAL_SWING_LIMIT_DEG:.0f} deg or more since rest (the swing is given): near a "
    "half turn no twist is defined.")


def _axial(stage: dict[str, Any]) -> str:
    """A stage's GH axial rotation since rest, or n/a with the swing that flags it."""
    if missing(stage["gh_axial_rotation_since_rest_deg"]):
        return f"n/a (swing {stage['gh_swing_since_rest_deg']:.0f})"
    return f"{stage['gh_axial_rotation_since_rest_deg']:+.0f}"


def _rom_protocol(protocol: str, m: dict[str, Any]) -> list[str]:
    """One protocol's stages, the posture of its most elevated stages and the GH torques there."""
    stages = [f"- {d}: " + ", ".join(f"{s['target_deg']:.0f} -> {s['settled_deg']:.0f}" for s in v)
              for d, v in m["stages"].items()]
    posture = ["| direction | stage target | tip to target (cm) | GH elevation | GH axial rotation since rest | "
               "ST upward rotation | SC protraction | SC retraction since rest | SC elevation | "
               "GH centre moved: anterior, up, lateral (mm) | target's elevation from the GH centre |",
               "|---|---|---|---|---|---|---|---|---|---|---|"]
    for d, v in m["stages"].items():
        s = max(v, key=lambda stage: stage["settled_deg"])
        shift = ", ".join(f"{1000 * x:.0f}" for x in s["gh_centre_shift_m"])
        posture.append(f"| {d} | {s['target_deg']:.0f} deg | {100 * s['tip_error_m']:.1f} | {s['gh_elevation_deg']:.0f} | "
                       f"{_axial(s)} | {s['st_upward_rotation_deg']:.0f} | {s['sc_protraction_deg']:.0f} | "
                       f"{s['sc_retraction_from_start_deg']:.0f} | {s['sc_elevation_deg']:.0f} | {shift} | "
                       f"{s['target_elevation_from_gh_deg']:.0f} |")
    trials = ["| direction | trial | ROM | GH elevation | GH axial rotation since rest | ST upward rotation | "
              "SC protraction |", "|---|---|---|---|---|---|---|"]
    for d in m["stages"]:
        trials += [f"| {d} | {t['trial']} | {t['settled_deg']:.1f} | {t['gh_elevation_deg']:.0f} | {_axial(t)} | "
                   f"{t['st_upward_rotation_deg']:.0f} | {t['sc_protraction_deg']:.0f} |" for t in m[f"{d}_top"]]
    return [f"### `{protocol}` targets", "", f"Target -> settled elevation per stage (deg), `{protocol}` targets, "
            "trial 1:", "", *stages, "",
            f"Each trial's most elevated stage, `{protocol}` targets (ISB angles in degrees, means over its settled "
            "window; GH axial rotation since rest + internal, see below):", "", *trials, "",
            _top_upward_rotation_note(), "",
            f"What trial 1's most elevated stage is made of, `{protocol}` targets (ISB angles in degrees, means over the "
            "settled window; the last column is the elevation at which the arm points at the target from the GH "
            "centre where it is, what the tracking goal asks for: below the stage's angle when a fixed target "
            "stays behind a GH centre that moved):", "", *posture, "", AXIAL_NOTE, "",
            *_gh_balance(m["gh_balance"], protocol)]


def _top_upward_rotation_note() -> str:
    """The scapula's upward rotation in vivo at the highest elevation Ludewig et al. 2009 report, per plane: the
    cost leaves the girdle's posture free, so a top stage may reach its elevation with the scapula turned the
    other way, which the ROM alone does not show."""
    data = rhythm.reference()
    top = data["humerothoracic_elevation_deg"][-1]
    values = ", ".join(f"{curves['st_upward_rotation'][-1]:.1f} deg in {plane}"
                       for plane, curves in data["planes"].items())
    return (f"For comparison: in vivo the scapula is rotated upward {values} at {top:.0f} deg of humerothoracic "
            "elevation, the highest Ludewig et al. 2009 report (the rhythm experiment's data); a negative ST upward "
            "rotation above is a scapula turned downward.")


def _gh_balance(balance: dict[str, Any], protocol: str) -> list[str]:
    """The GH torques about the arm's elevation axis at each direction's most elevated stage (gh_balance.py)."""
    rows = ["| direction | stage target (deg) | muscles (MPC) | elevators at u = 1 | ligaments | gravity | "
            "rest (contacts, damping, inertia) | elevators at u >= 0.95 | ligament torques |",
            "|---|---|---|---|---|---|---|---|---|"]
    for d, b in balance.items():
        ligaments = ", ".join(f"{name} {torque:.1f}" for name, torque in b["ligaments"].items()) or "none"
        rows.append(f"| {d} | {b['target_deg']:.0f} | {b['muscles_nm']:.1f} | {b['elevator_capacity_nm']:.1f} | "
                    f"{b['ligaments_nm']:.1f} | {b['gravity_nm']:.1f} | {b['rest_nm']:.1f} | "
                    f"{len(b['saturated_elevators'])} of {b['elevators']}: {', '.join(b['saturated_elevators']) or '-'} | "
                    f"{ligaments} |")
    return [f"What holds the humerus there, `{protocol}` targets: glenohumeral torques (N·m, means over the settled window) about the "
            "axis that raises the arm (humerus axis x thorax up), positive raising. 'Elevators at u = 1' is the "
            "muscles' torque with every muscle that raises the arm at full activation and the rest as recorded: a "
            "stage whose elevators are near u = 1 with that torque spent against ligaments and gravity is limited "
            "by capacity in that posture, not by the planner's effort weight.", "", *rows, ""]


def _ligaments(m: dict[str, Any]) -> list[str]:
    w, wo = m["with"], m["without"]
    rows = ["| quantity | paper | with ligaments | without ligaments | Welch p |", "|---|---|---|---|---|"]
    for key, label, paper, scale, unit in (
            ("scapula_spine_distance_m", "scapula COM to midsagittal plane", PAPER_TEXT["ligaments_distance"], 100,
             " cm"),
            ("oscillation_deg", "clavicle and scapula oscillation", PAPER_TEXT["ligaments_oscillation"], 1, " deg"),
            ("final_error_m", "final tip error", "-", 100, " cm"),
            ("rms_error_m", "RMS tip error", "-", 100, " cm")):
        rows.append(f"| {label} (`ligaments.{{with,without}}.{key}`) | {paper} "
                    f"| {spread(w[key], w[key + '_std'], scale=scale, unit=unit)} "
                    f"| {spread(wo[key], wo[key + '_std'], scale=scale, unit=unit)} | {p_value(wo.get(key + '_p'))} |")
    closer = wo["scapula_spine_distance_m"] < w["scapula_spine_distance_m"]
    more = wo["oscillation_deg"] > w["oscillation_deg"]
    return ["## 3. Ligaments", "",
            f"Semicircle raise of side {m['side']}, {m['trials']} trials (seeds) each, mean ± sample sd over trials; "
            f"p: two-sided Welch t-test, with against without. Oscillation: {m['oscillation_measure']}.", "", *rows, "",
            f"Ours: on average the scapula sits {'closer to' if closer else 'farther from'} the spine and the "
            f"clavicle and scapula oscillate {'more' if more else 'less'} without ligaments; the p-values say "
            "how likely differences this large are from trial-to-trial spread alone.", ""]


def _max_force(m: dict[str, Any]) -> list[str]:
    models = m["models"]
    names = list(m[models[0]]["peak_ratio_by_muscle"])
    pairs = ", ".join(f"{a} vs {b}" for a, b in m["pairs"])
    paper = {"estimated": "-", "averaged": "-", "paper_emf": "none named over 1 (Table III forces)",
             "paper_amf": PAPER_TEXT["max_force"]}
    summary = ["| quantity | " + " | ".join(models) + " |", "|---|" + "---|" * len(models)]
    summary.append("| the paper, for the same forces | " + " | ".join(paper.get(v, "-") for v in models) + " |")
    summary.append("| muscles whose mean ratio exceeds 1 (`max_force.<model>.muscles_over_1`) | "
                   + " | ".join(", ".join(m[v]["muscles_over_1"]) or "none" for v in models) + " |")
    summary.append("| ... carried by (the larger part at the peak: active gain·act or passive bias) | "
                   + " | ".join(", ".join(f"{n}: {part}" for n, part in m[v]["over_1_carried_by"].items()) or "-"
                                for v in models) + " |")
    summary.append("| muscles whose passive part alone exceeds 1 | "
                   + " | ".join(", ".join(m[v]["passive_over_1"]) or "none" for v in models) + " |")
    summary.append(f"| scapula COM to midsagittal plane, mean ± sd (p against) "
                   f"[paper: {PAPER_TEXT['max_force_scapula']}] | "
                   + " | ".join(spread(m[v]["scapula_spine_distance_m"], m[v]["scapula_spine_distance_m_std"],
                                        scale=100, unit=" cm")
                                + (f" (p {p_value(m[v]['scapula_spine_distance_m_p'])} vs {m[v]['p_against']})"
                                   if "scapula_spine_distance_m_p" in m[v] else "") for v in models) + " |")
    header = ("| muscle | Fmax [N] (" + " / ".join(models) + ") "
              + "".join(f"| {v}: peak of mean ± sd (active + passive) | {v}: trial peak ± sd " for v in models)
              + "| p (trial peaks; " + ", ".join(f"{v} vs {m[v]['p_against']}" for v in models
                                                 if "trial_peak_ratio_by_muscle_p" in m[v]) + ") |")
    rows = [header, "|---|---" + "|---|---" * len(models) + "|---|"]
    compared = [v for v in models if "trial_peak_ratio_by_muscle_p" in m[v]]
    for n in names:
        cells = [" / ".join(f"{m[v]['fmax_by_muscle_n'][n]:.0f}" for v in models)]
        for v in models:
            cells.append(spread(m[v]["peak_ratio_by_muscle"][n], m[v]["peak_ratio_by_muscle_std"][n])
                         + f" ({m[v]['peak_active_ratio_by_muscle'][n]:.2f} + "
                         f"{m[v]['peak_passive_ratio_by_muscle'][n]:.2f})")
            cells.append(spread(m[v]["trial_peak_ratio_by_muscle"][n], m[v]["trial_peak_ratio_by_muscle_std"][n]))
        cells.append(", ".join(p_value(m[v]["trial_peak_ratio_by_muscle_p"][n]) for v in compared) or "n/a")
        rows.append(f"| {n} | " + " | ".join(cells) + " |")
    return ["## 4. Maximum muscle force", "",
            f"Semicircle raise of side {m['side']}, {m['trials']} trials per Fmax model: ours (estimated from volume, "
            "and side-averaged) and the paper's Table III (EMF, and its average AMF = 276.9 N) on our model; "
            f"p: two-sided Welch t-test ({pairs}). \"peak of mean\" is the highest point of the mean tension/Fmax "
            "curve (what the paper's figure shows), with the trials' sd at that time, split into MuJoCo's active "
            "part (gain·activation: Fmax·FL·FV·act) and passive part (bias: Fmax·fpmax·FP(l), rising past the "
            "optimal length), which the paper's \"stretched fully\" reading of a ratio over 1 refers to; "
            "\"trial peak\" is each trial's own highest ratio, averaged, and is what the p-value compares.", "",
            *summary, "", *rows, ""]


def _penetration(m: dict[str, Any]) -> list[str]:
    rows = [f"| {bone} | {depth:.1f} mm |" for bone, depth in m["by_bone_mm"].items()]
    verdict = "within" if m["within_goal"] else "over"
    return ["## Penetration into the rib cage", "",
            f"Measure: {m['measure']}, every {m['every_steps']} steps of every run. Deepest: "
            f"**{m['max_mm']:.1f} mm** ({m['worst_run']}), {verdict} the {m['goal_mm']:g} mm goal "
            "(`penetration.max_mm`; per run in `penetration.by_run_mm`).", "",
            "| bone | deepest over all runs |", "|---|---|", *rows, ""]


def _ligament_load(m: dict[str, Any]) -> list[str]:
    rows = [f"| {name} | {band['ligament']} | {100 * band['strain']:.0f} % | {band['tension_n']:.0f} N | {band['run']} |"
            for name, band in m["bands"].items()]
    over = m["over_failure_strain"]
    return ["## Ligament load", "",
            f"Each band's largest strain past its slack length, (length - slack) / slack, and its tension then, every "
            f"{m['every_steps']} steps of every run with ligaments (`ligament_load`). A band is a linear spring "
            "without failure, so the model lets a controller stretch it past what tissue survives; for context, "
            f"{m['failure_source']}. Bands past {100 * m['failure_strain']:.0f} % in some run: "
            f"**{len(over)} of {len(m['bands'])}**" + (f" ({', '.join(over)})." if over else "."), "",
            "| band | ligament | largest strain | tension then | run |", "|---|---|---|---|---|", *rows, ""]


SECTIONS = {"penetration": _penetration, "ligament_load": _ligament_load, "tracking": _tracking, "rom_deg": _rom,
            "ligaments": _ligaments, "max_force": _max_force, "rhythm": rhythm_section}


def write_report(path: Path, metrics: dict[str, Any], figures: dict[str, dict[str, str]]) -> Path:
    """Sections in experiment order, each with its table and then its figures (section -> file -> caption)."""
    settings = metrics["settings"]
    lines = ["# Shoulder MPC experiments", "",
             f"Settings `{settings['name']}`; planner: {settings['trial_planner']}; total {metrics['runtime_s']:.0f} s wall "
             f"({metrics['mpc_wall_s']:.0f} s of it MPC runs) with {metrics['workers']} worker processes of "
             f"{metrics['planner']['nthread']} rollout threads each; overall realtime factor "
             f"{metrics['overall_realtime_factor']:.2f} (per run, while the runs shared the machine). "
             "Numbers are in `metrics.json`.", ""]
    for key, section in SECTIONS.items():
        if key in metrics:
            lines += section(metrics[key])
            lines += [f"![{caption}]({name})\n\n*{caption}*\n" for name, caption in figures.get(key, {}).items()]
    if metrics["warnings"]:
        lines += ["## Warnings", "", *(f"- {w}" for w in metrics["warnings"]), ""]
    path.write_text("\n".join(lines))
    return path
