"""shoulder-experiments: the paper's MPC experiments on the compiled models, with figures and a report.

1. tracking      a static target and the 1 s semicircle raise
2. range of motion  abduction, forward flexion, backward extension
3. ligaments     the raise with and without ligaments, several seeds
4. maximum force the raise with each Fmax model (estimated, averaged; the paper's Table III EMF
                 and AMF), several seeds, each tension split into active and passive parts
5. rhythm        slow abduction and flexion with and without ligaments: ISB girdle
                 angles against humerothoracic elevation beside in-vivo bone-pin data

Every MPC run is independent, so all of them go to `--workers` processes at
once; each experiment then reads its runs. Every comparison of two
conditions gives mean +- sd over its trials and a two-sided Welch p-value.
Trials differ by seed: the planner is the gradient one with noisy trials
(`explore`, seeded per trial) beside its line search (TRIAL_PLANNER).
Each writes its numbers into <out>/metrics.json and its figures as PNG;
<out>/report.md shows all of them beside the paper's (and in-vivo) values. With --export
every simulated run is also written to <out>/export/<run>/ as OpenSim
.mot/.sto, CSV and MuJoCo keyframes (docs/export.md).

Exit codes: 0 done, 2 bad input (a model or its report not found or unusable,
--workers below 1).
"""

from __future__ import annotations

import dataclasses
import json
import math
import sys
import time
import warnings
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from shoulder_runtime import console
from shoulder_runtime.anatomy import isb, isb_landmarks
from shoulder_runtime.control import trajectories
from shoulder_runtime.control.cli import describe, forward_target
from shoulder_runtime.control.closed_loop import Run
from shoulder_runtime.control.metrics import (detrended_rms, final_error, muscle_fmax, passive_ratio, replay, rms_error,
                                              tension_ratio, window)
from shoulder_runtime.contact import PenetrationMeter, scapulothoracic
from shoulder_runtime.control.planner import PlannerConfig, load_model
from shoulder_runtime.experiments import ligament_load, plots, rhythm, stats
from shoulder_runtime.experiments.gh_balance import gh_balance
from shoulder_runtime.experiments.jobs import Job, Outcome, default_workers, planner_for, run_jobs
from shoulder_runtime.experiments.render import Snapshots, save_png
from shoulder_runtime.experiments.report import write_report
from shoulder_runtime.export import Motion, export_motion
from shoulder_runtime.model.index import reference_data
from shoulder_runtime.model.report import InputError, Report, report_beside
from shoulder_runtime.model.skeleton import Skeleton, angle_from_down_deg

# Model key -> file name; `stem` is --stem.
# paper_emf / paper_amf: specs/shoulder-paper-forces.yaml (the default with the paper's Table III
# forces), built and averaged.
MODEL_FILES = {"estimated": "{stem}.xml", "averaged": "{stem}-averaged.xml",
               "no-ligaments": "{stem}-no-ligaments.xml",
               "paper_emf": "{stem}-paper-forces.xml", "paper_amf": "{stem}-paper-forces-averaged.xml"}
# Experiment 4's Fmax models and the pairs it compares (p-values sit on the second of each pair).
# Another model is one entry here, one in MODEL_FILES and, if it has a partner, one pair.
FORCE_MODELS = ("estimated", "averaged", "paper_emf", "paper_amf")
FORCE_PAIRS = (("estimated", "averaged"), ("paper_emf", "paper_amf"), ("estimated", "paper_emf"))
FORCE_LABELS = {"estimated": "Estimated Fmax (ours)", "averaged": "Averaged Fmax (ours)",
                "paper_emf": "Paper EMF (Table III)", "paper_amf": "Paper AMF (276.9 N)"}
LIGAMENT_CONDITIONS = {"with": "estimated", "without": "no-ligaments"}
RAISE_S = 1.0  # the paper's semicircle takes one second
SETTLE_S = 0.3  # after the raise, motion this long is the approach, not the steady state
REPLAY_EVERY = 5  # steps between the poses that angle time series are taken from
RHYTHM_PLANES = ("abduction", "flexion")


@dataclass(frozen=True)
class Settings:
    name: str
    static_s: float  # static target run length
    raise_s: float  # semicircle run length: the 1 s raise, then a hold
    rom_angles: dict[str, tuple[float, ...]]  # target elevations stepped through, degrees
    rom_hold_s: float  # time at each target elevation but the last
    rom_final_hold_s: float  # time at the last, the end of the range asked for
    trials: int  # seeds per condition (ligaments, Fmax model, rhythm)
    rhythm_raise_s: float  # rest to 180 deg target elevation
    rhythm_hold_s: float  # then held this long
    planner: dict[str, Any] = field(default_factory=dict)  # overrides of the default planner


ROM_STAGES_DEG = {"abduction": (30, 60, 90, 120, 150, 180), "flexion": (30, 60, 90, 120, 150, 180),
                  "extension": (15, 30, 45, 60, 75)}
# The last ROM stage (180 / 180 / 75 deg) asks for the end of the range, which a clinical active ROM does not
# time-limit: it is held three stage holds (declared before the session 10 comparison below; with TRIAL_PLANNER it
# changed no direction's mean over seeds 30-37 by more than 1.9 deg, p >= 0.19, against the same runs with
# --final-hold equal to the stage hold; the 0.24 s planners below went on rising during it). A ROM is taken per
# trial (seed), `trials` of them: single runs split between two outcomes.
FULL = Settings("full", static_s=3.0, raise_s=3.0, rom_angles=ROM_STAGES_DEG, rom_hold_s=0.8, rom_final_hold_s=2.4,
                trials=8, rhythm_raise_s=4.0, rhythm_hold_s=0.5)
# The quick run steps the ROM targets through the full run's stages, held shorter, over fewer trials. With 60 deg
# steps (60, 120, 180) the target's jump itself decided the flexion ROM: on seeds 0-14, 4 of 15 quick runs stalled at
# 102-114 deg (a scapula slid forward at the 60 -> 120 step tightens the posterior capsule, about 900 N against 16-17
# N m), none of the full run's; over seeds 0-9, 30 deg steps held 0.6 s gave 154.2 +- 2.4 deg, none stalled, against
# 137.4 +- 26.9, and the full run 157.8 +- 5.3 (session 9, main e2be9ff: `tools/rom_seeds.py run out/shoulder.xml
# --settings quick --directions flexion --seeds 0 1 2 3 4 5 6 7 8 9 --angles 30 60 90 120 150 180 --hold 0.6`, from
# before the last stage was held longer: add `--final-hold 0.6`).
QUICK = Settings("quick", static_s=1.5, raise_s=2.0, rom_angles=ROM_STAGES_DEG, rom_hold_s=0.6, rom_final_hold_s=1.8,
                 trials=3, rhythm_raise_s=2.0, rhythm_hold_s=0.3)
# Only for tests: every key and figure, numbers meaningless.
SMOKE = Settings("smoke", static_s=0.3, raise_s=1.5,
                 rom_angles={"abduction": (90,), "flexion": (90,), "extension": (45,)}, rom_hold_s=0.3,
                 rom_final_hold_s=0.3, trials=2, rhythm_raise_s=0.6, rhythm_hold_s=0.1, planner={"horizon_s": 0.1})
# The default (gradient) planner is deterministic: its trials would be one run repeated. With
# noisy copies of the nominal tried beside the line search, each seeded by its trial, the trials
# are independent samples of the controller (4: the planner's documented setting, 16 % more rollouts).
# They share their start until a noisy trial first beats the line search (0.6-0.7 s into the raise).
TRIAL_PLANNER = {"method": "gradient", "explore": 4}
# The ROM runs use it too. Planners with a horizon that spans the girdle's motion (0.24 s, two knots, held or linear)
# were compared with it under a pre-registered rule (session 10, main 84979cc, seeds 30-37, `shoulder` targets, the
# stages held as above; `tools/rom_seeds.py run out/shoulder.xml --seeds 30 31 32 33 34 35 36 37 --name C --planner
# '{"horizon_s": 0.24, "knots": 2}'`, then `compare`): flexion rose in quick (+16.1 deg held, p 0.004; +13.0 linear,
# p 0.001) but not significantly in full (+6.4, p 0.26; +6.2, p 0.15; each planner's trials split between 177-180
# deg and 146-165), so neither was adopted (docs/studies/rom-planner-2026-12-22.md). The stall itself was the model's:
# the single subscapularis path, fully active at the top, turned the humerus internally against the posterior
# capsule; as Seth 2019's three strands (session 11) every trial of seeds 0-9 reaches 173-175 deg of flexion with
# this planner (docs/studies/subscapularis-strands-2026-12-22.md).
ROM_SETTLED_SHARE = 0.3  # a stage's settled elevation is the mean over this last share of its hold
PAPER = {"rom_deg": {"abduction": 180.0, "flexion": 180.0, "extension": 50.0}}


# --- target builders: module-level, so that a Job carrying one pickles into a worker ---

def semicircle_targets(skeleton: Skeleton, data: mujoco.MjData, *, side: str) -> trajectories.Targets:
    return trajectories.semicircle(skeleton, data, [side], RAISE_S)


def forward_targets(skeleton: Skeleton, data: mujoco.MjData, *, side: str) -> trajectories.Targets:
    point = forward_target(skeleton, data, side)  # arm raised 90 degrees forward: reachable
    return trajectories.combine(skeleton, trajectories.held(skeleton, data) | {side: trajectories.fixed(point)})


# The ROM experiment's two ways to place a stage's target, both one arm length from the GH centre along the
# stage's direction in the thorax frame; the goal is judged on ROM_JUDGED_ON.
ROM_PROTOCOLS = {
    "fixed": "a point on the arc about the GH centre at the start, fixed to the resting shoulder",
    "shoulder": "the GH centre where it is at every step, plus one arm length along the stage's direction",
}
ROM_JUDGED_ON = "shoulder"
ROM_JUDGED_BECAUSE = (
    "a clinical ROM (Kapandji, the paper's source for 180/180/50) is the humerus's angle against the trunk: the "
    "subject raises the arm and no point is prescribed, while a point fixed over the resting shoulder falls inside "
    "the arm's reach once the girdle lifts the GH centre (3-8 cm by full elevation in vivo), so its tip-distance "
    "cost penalises the in-vivo shoulder lift")


def stepped_targets(skeleton: Skeleton, data: mujoco.MjData, *, side: str, direction: str,
                    angles: tuple[float, ...], hold_s: float, protocol: str = "fixed") -> trajectories.Targets:
    """`side` stepped through `angles` in `direction`, the other side held; `protocol` one of ROM_PROTOCOLS."""
    arc = trajectories.Arc.around_shoulder(skeleton, data, side, direction)
    paths = trajectories.held(skeleton, data) | {side: trajectories.stepped_path(arc, list(angles), hold_s)}
    targets = trajectories.combine(skeleton, paths)
    if protocol == "fixed":
        return targets
    if protocol == "shoulder":
        return trajectories.ShoulderRelative.about_shoulders(skeleton, data, targets, [side])
    raise ValueError(f"ROM protocol must be one of {list(ROM_PROTOCOLS)}, got {protocol!r}")


def raise_targets(skeleton: Skeleton, data: mujoco.MjData, *, side: str, direction: str, seconds: float
                  ) -> trajectories.Targets:
    """From the rest elevation to 180 degrees in `direction`'s plane, in `seconds`, the other side held."""
    arc = trajectories.Arc.around_shoulder(skeleton, data, side, direction)
    path = trajectories.raise_path(arc, skeleton.elevation_deg(data, side), 180.0, seconds)
    return trajectories.combine(skeleton, trajectories.held(skeleton, data) | {side: path})


@dataclass
class Context:
    out: Path
    models: dict[str, Path]  # model key -> model file
    settings: Settings
    planner: PlannerConfig
    workers: int = 1
    section: str = ""  # the experiment being summarised; its figures are filed under it
    figures: dict[str, dict[str, str]] = field(default_factory=dict)  # section -> figure file -> caption
    warnings: list[str] = field(default_factory=list)
    export: bool = False  # write every run's motion to <out>/export/<label>/
    penetration_mm: dict[Hashable, dict[str, float]] = field(default_factory=dict)  # job key -> bone -> deepest
    simulated_s: float = 0.0
    wall_s: float = 0.0
    _loaded: dict[str, tuple[mujoco.MjModel, Skeleton, Report]] = field(default_factory=dict)

    def load(self, key: str) -> tuple[mujoco.MjModel, Skeleton, Report]:
        """The model with tip sensors, its skeleton and its report (keyframe, names); loaded once."""
        if key not in self._loaded:
            report = report_beside(self.models[key])
            model = load_model(self.models[key], report)
            self._loaded[key] = (model, Skeleton.of(model, report), report)
        return self._loaded[key]

    def skeleton(self, key: str) -> Skeleton:
        return self.load(key)[1]

    def figure(self, path: Path, caption: str) -> None:
        self.figures.setdefault(self.section, {})[path.name] = caption


Runs = dict[Hashable, Run]


def steady(run: Run) -> np.ndarray:
    """Mask of the steady state after the raise: from RAISE_S + SETTLE_S on."""
    return window(run.times, RAISE_S + SETTLE_S)


def compared(values: dict[str, dict[str, list[float]]], pairs: tuple[tuple[str, str], ...]) -> dict[str, Any]:
    """Per condition: each number's mean, `_std` (sample sd) and its trials; per pair, `_p` (two-sided
    Welch) on the pair's second condition, which names the first in `p_against`."""
    results: dict[str, Any] = {}
    for condition, numbers in values.items():
        results[condition] = {}
        for key, trials in numbers.items():
            mean, sd = stats.mean_sd(trials)
            results[condition] |= {key: mean, f"{key}_std": sd}
        results[condition]["trials"] = numbers
    for first, second in pairs:
        results[second] |= {f"{key}_p": stats.welch_p(values[first][key], values[second][key])
                            for key in values[first]}
        results[second]["p_against"] = first
    return results


# --- 1. tracking ---

def tracking_jobs(ctx: Context) -> dict[Hashable, Job]:
    side = ctx.skeleton("estimated").sides[0]
    return {"static": Job("tracking static", "estimated", partial(forward_targets, side=side), ctx.settings.static_s),
            "semicircle": Job("tracking semicircle", "estimated", partial(semicircle_targets, side=side),
                              ctx.settings.raise_s)}


def tracking(ctx: Context, runs: Runs) -> dict[str, Any]:
    model, skeleton, _ = ctx.load("estimated")
    side = skeleton.sides[0]
    k = skeleton.sides.index(side)
    static, raised = runs["static"], runs["semicircle"]
    plots.error_vs_time({"static target": (static.times, static.errors[:, k]),
                         "semicircle raise": (raised.times, raised.errors[:, k])},
                        ctx.out / "tracking_error.png", f"Elbow tip error, side {side}")
    ctx.figure(ctx.out / "tracking_error.png", "Elbow tip to target distance against time (moving side).")
    with Snapshots(model, skeleton) as shots:
        for name, run in (("static", static), ("semicircle", raised)):
            save_png(ctx.out / f"tracking_{name}.png", shots.image(run.qpos[-1], "front", run.targets[-1]))
            ctx.figure(ctx.out / f"tracking_{name}.png", f"Final posture, {name} target (magenta: targets).")

    def numbers(run: Run) -> dict[str, float]:
        return {"rms_error_m": rms_error(run, side), "final_error_m": final_error(run, side),
                "realtime_factor": run.realtime_factor, "cpu_s_per_simulated_s": run.cpu_s / run.seconds}

    total = (static.seconds + raised.seconds) / (static.wall_s + raised.wall_s)
    return {"side": side, "rms_error_m": rms_error(raised, side), "final_error_m": final_error(raised, side),
            "realtime_factor": total, "static": numbers(static) | {"target_m": static.targets[0, k].tolist()},
            "semicircle": numbers(raised)}


# --- 2. range of motion ---

# What a stage's elevation is made of (anatomy.isb names): the glenohumeral share, the scapula's upward rotation
# on the thorax, and the clavicle's protraction and elevation, which move the GH centre off the centre of the
# target arc (the arc is drawn around the GH centre at the start).
ROM_POSTURE_ANGLES = ("gh_elevation", "st_upward_rotation", "sc_protraction", "sc_elevation")
# What each trial's most elevated stage is made of (rom_deg.<protocol>.<direction>_top): with the single subscapularis
# path the flexion trials that stalled ended with the humerus turned internally and the clavicle protracted
# (docs/studies/rom-planner-2026-12-22.md); with its three strands every trial reaches 173-175 deg (seeds 0-9 and
# the full run), with the scapula turned downward (docs/studies/subscapularis-strands-2026-12-22.md).
ROM_TOP_POSTURE = ("gh_elevation_deg", "gh_axial_rotation_since_rest_deg", "gh_swing_since_rest_deg",
                   "st_upward_rotation_deg", "sc_protraction_deg")


def gh_axial_rotation(model: mujoco.MjModel, skeleton: Skeleton, rest: np.ndarray, poses: np.ndarray, side: str
                      ) -> dict[str, float]:
    """The humerus's axial rotation on the scapula since the `rest` pose (anatomy.isb.axial_rotation_since_rest,
    deg, + internal) averaged over `poses` (a circular mean, so a turn near +-180 does not average to 0; NaN when
    any pose is flagged), and the largest swing of its long axis since rest among them (deg)."""
    bodies = isb_landmarks.GirdleBodies.of(skeleton, side)
    start = replay(model, rest[None], lambda d: isb_landmarks.gh_rotation(d, bodies))[0]
    # The landmark frames are those of a right side already: no second mirroring.
    turns = np.array([isb.axial_rotation_since_rest(start, now, lateral=1.0)
                      for now in replay(model, poses, lambda d: isb_landmarks.gh_rotation(d, bodies))])
    twist, swing = np.radians(turns[:, 0]), turns[:, 1]
    mean = math.degrees(math.atan2(np.mean(np.sin(twist)), np.mean(np.cos(twist))))
    return {"gh_axial_rotation_since_rest_deg": mean, "gh_swing_since_rest_deg": float(swing.max())}


def settled_posture(model: mujoco.MjModel, skeleton: Skeleton, run: Run, mask: np.ndarray, side: str
                    ) -> dict[str, float]:
    """Mean tip-to-target distance, ISB angles (deg), the clavicle's retraction and the humerus's axial rotation
    on the scapula since the start (deg; gh_axial_rotation), GH-centre displacement from the start (m, thorax frame: anterior, up, lateral) and the target's elevation
    seen from the GH centre where it is (deg) over the samples in `mask`.

    The fixed protocol's stage targets lie on an arc about the GH centre at the start, so once the shoulder
    moves, the elevation at which the arm points at the target (what the tip-distance cost asks for) is the last
    figure, not the stage's nominal angle; the shoulder protocol's targets move with the GH centre, so there it is
    the stage's angle."""
    k = skeleton.sides.index(side)
    poses = run.qpos[mask][::REPLAY_EVERY]
    frames = replay(model, poses, lambda d: (skeleton.shoulder(d, side), -skeleton.thorax_rotation(d)[:, 1]))
    reach = [angle_from_down_deg(target - gh, down)
             for target, (gh, down) in zip(run.targets[mask][::REPLAY_EVERY, k], frames)]
    angles = rhythm.angle_series(model, skeleton, poses, side)
    at_start = rhythm.angle_series(model, skeleton, run.qpos[:1], side)
    start, lateral = replay(model, run.qpos[:1], lambda d: skeleton.shoulder(d, side))[0], skeleton.arms[side].lateral
    moved = replay(model, poses, lambda d: skeleton.thorax_rotation(d).T @ (skeleton.shoulder(d, side) - start))
    shift = np.mean(moved, axis=0) * np.array([1.0, 1.0, lateral])
    return ({"tip_error_m": float(run.errors[mask, k].mean())}
            | {f"{name}_deg": float(np.mean(angles[name])) for name in ROM_POSTURE_ANGLES}
            | {"sc_retraction_from_start_deg": float(at_start["sc_protraction"][0] - np.mean(angles["sc_protraction"]))}
            | gh_axial_rotation(model, skeleton, run.qpos[0], poses, side)
            | {"gh_centre_shift_m": shift.tolist(), "target_elevation_from_gh_deg": float(np.mean(reach))})


def rom_stage_bounds(count: int, hold_s: float, final_hold_s: float) -> list[tuple[float, float]]:
    """(start, end) of each of a ROM run's `count` stages (s): every stage held hold_s, the last final_hold_s."""
    starts = [i * hold_s for i in range(count)]
    return [(start, start + (final_hold_s if i == count - 1 else hold_s)) for i, start in enumerate(starts)]


def rom_settled_windows(times: np.ndarray, count: int, hold_s: float, final_hold_s: float) -> list[np.ndarray]:
    """Each stage's settled window: the last ROM_SETTLED_SHARE of its hold."""
    return [window(times, end - ROM_SETTLED_SHARE * (end - start), end)
            for start, end in rom_stage_bounds(count, hold_s, final_hold_s)]


def rom_job(side: str, direction: str, angles: tuple[float, ...], settings: Settings, protocol: str,
            seed: int) -> Job:
    """One ROM trial: `side` stepped through `angles` in `direction` on `protocol`'s targets."""
    hold, final = settings.rom_hold_s, settings.rom_final_hold_s
    # trials are numbered from 1 in labels, as the other experiments' runs are
    return Job(f"rom {protocol} {direction} {seed + 1}", "estimated",
               partial(stepped_targets, side=side, direction=direction, angles=angles, hold_s=hold,
                       protocol=protocol),
               rom_stage_bounds(len(angles), hold, final)[-1][1], seed=seed)


def rom_jobs(ctx: Context) -> dict[Hashable, Job]:
    """`trials` seeds per protocol and direction: one run's ROM depends on where its planner's noise took the girdle."""
    side = ctx.skeleton("estimated").sides[0]
    return {(protocol, direction, trial): rom_job(side, direction, angles, ctx.settings, protocol, seed=trial)
            for protocol in ROM_PROTOCOLS for direction, angles in ctx.settings.rom_angles.items()
            for trial in range(ctx.settings.trials)}


def rom_settled(model: mujoco.MjModel, skeleton: Skeleton, run: Run, count: int, settings: Settings, side: str
                ) -> tuple[np.ndarray, list[np.ndarray], list[float]]:
    """A ROM run's elevation at every step, its `count` stages' settled windows and their mean elevations (deg)."""
    elevation = np.array(replay(model, run.qpos, lambda d: skeleton.elevation_deg(d, side)))
    windows = rom_settled_windows(run.times, count, settings.rom_hold_s, settings.rom_final_hold_s)
    return elevation, windows, [float(elevation[w].mean()) for w in windows]


def rom_top_posture(model: mujoco.MjModel, skeleton: Skeleton, run: Run,
                    reading: tuple[np.ndarray, list[np.ndarray], list[float]], side: str) -> dict[str, float]:
    """A trial's most elevated stage (its ROM) and ROM_TOP_POSTURE there, from its `rom_settled` reading."""
    _, windows, settled = reading
    top = int(np.argmax(settled))
    posture = settled_posture(model, skeleton, run, windows[top], side)
    return {"settled_deg": settled[top]} | {key: posture[key] for key in ROM_TOP_POSTURE}


def rom_protocol(ctx: Context, runs: Runs, protocol: str) -> dict[str, Any]:
    """Per direction of one protocol, the ROM (highest settled stage) of every trial with their mean and sd; what
    the first trial's stages are made of, its GH torques at the most elevated stage, and its figures."""
    model, skeleton, _ = ctx.load("estimated")
    side = skeleton.sides[0]
    rom, stages, series, images, balance = {}, {}, {}, {}, {}
    with Snapshots(model, skeleton) as shots:
        for direction, angles in ctx.settings.rom_angles.items():
            readings = [rom_settled(model, skeleton, runs[protocol, direction, trial], len(angles), ctx.settings,
                                    side) for trial in range(ctx.settings.trials)]
            rom[f"{direction}_trials"] = [max(settled) for _, _, settled in readings]
            rom[f"{direction}_top"] = [rom_top_posture(model, skeleton, runs[protocol, direction, trial], reading,
                                                       side) | {"trial": trial + 1}
                                       for trial, reading in enumerate(readings)]
            rom[direction], rom[f"{direction}_std"] = stats.mean_sd(rom[f"{direction}_trials"])
            run, (elevation, windows, settled) = runs[protocol, direction, 0], readings[0]
            best = int(np.argmax(settled))
            stages[direction] = [{"target_deg": float(a), "settled_deg": s} | settled_posture(model, skeleton, run, w, side)
                                 for a, s, w in zip(angles, settled, windows)]
            series[direction] = (run.times, elevation)
            every = slice(None, None, REPLAY_EVERY)
            balance[direction] = {"target_deg": float(angles[best])} | gh_balance(
                model, skeleton, run.qpos[windows[best]][every], run.ctrl[windows[best]][every],
                run.force[windows[best]][every], side)
            last = int(np.flatnonzero(windows[best])[-1])
            view = "front" if direction == "abduction" else side
            images[f"{direction} {settled[best]:.0f} deg"] = shots.image(run.qpos[last], view, run.targets[last])
    plots.elevation_vs_time(series, ctx.out / f"rom_elevation_{protocol}.png", PAPER["rom_deg"])
    ctx.figure(ctx.out / f"rom_elevation_{protocol}.png",
               f"Humeral elevation against time while the target steps out ({protocol} targets, trial 1).")
    plots.images_side_by_side(images, ctx.out / f"rom_postures_{protocol}.png")
    ctx.figure(ctx.out / f"rom_postures_{protocol}.png", f"Most elevated settled posture in each direction "
                                                          f"({protocol} targets, trial 1).")
    return rom | {"target": ROM_PROTOCOLS[protocol], "stages": stages, "gh_balance": balance}


def range_of_motion(ctx: Context, runs: Runs) -> dict[str, Any]:
    """Both target protocols (ROM_PROTOCOLS), each under its own key; the goal is judged on ROM_JUDGED_ON."""
    return {protocol: rom_protocol(ctx, runs, protocol) for protocol in ROM_PROTOCOLS} | {
        "side": ctx.skeleton("estimated").sides[0], "trials": ctx.settings.trials, "hold_s": ctx.settings.rom_hold_s,
        "final_hold_s": ctx.settings.rom_final_hold_s, "settled_share": ROM_SETTLED_SHARE,
        "judged_on": ROM_JUDGED_ON, "judged_because": ROM_JUDGED_BECAUSE}


# --- 3. ligaments ---

def bone_angle_series(model: mujoco.MjModel, skeleton: Skeleton, run: Run, side: str
                      ) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Times and clavicle, scapula, humerus rotation (deg, relative to the thorax) from the run's start."""
    first = replay(model, run.qpos[:1], lambda d: skeleton.bone_rotations(d, side))[0]
    angles = replay(model, run.qpos[::REPLAY_EVERY], lambda d: skeleton.bone_rotation_deg(d, side, first))
    return run.times[::REPLAY_EVERY], {bone: np.array([a[bone] for a in angles]) for bone in angles[0]}


def ligament_trial(model: mujoco.MjModel, skeleton: Skeleton, run: Run, side: str) -> dict[str, Any]:
    """Steady-state scapula distance, oscillation and tracking of one raise, and its angle series."""
    times, angles = bone_angle_series(model, skeleton, run, side)
    hold = times >= RAISE_S + SETTLE_S
    distance = replay(model, run.qpos[steady(run)], lambda d: skeleton.scapula_spine_distance(d, side))
    oscillation = np.sqrt(np.mean([detrended_rms(angles[b][hold]) ** 2 for b in ("clavicle", "scapula")]))
    return {"scapula_spine_distance_m": float(np.mean(distance)), "oscillation_deg": float(oscillation),
            "final_error_m": final_error(run, side), "rms_error_m": rms_error(run, side),
            "series": (times, angles)}


def ligament_side(ctx: Context) -> str:
    """The paper raises the left arm here; the report lists right before left, so the last side is the
    left one when the model has both (and the only one of a one-sided model)."""
    return ctx.skeleton("estimated").sides[-1]


def ligament_jobs(ctx: Context) -> dict[Hashable, Job]:
    side = ligament_side(ctx)
    return {(key, trial): Job(f"ligaments {key} {trial + 1}", variant, partial(semicircle_targets, side=side),
                              ctx.settings.raise_s, seed=trial)
            for key, variant in LIGAMENT_CONDITIONS.items() for trial in range(ctx.settings.trials)}


def ligaments(ctx: Context, runs: Runs) -> dict[str, Any]:
    """The raise with and without ligaments, `trials` seeds each: a one-seed difference can be noise."""
    side = ligament_side(ctx)
    numbers, panels, images = {}, {}, {}
    for (key, variant), label in zip(LIGAMENT_CONDITIONS.items(), ("With ligaments", "Without ligaments")):
        model, skeleton, _ = ctx.load(variant)
        trials = [ligament_trial(model, skeleton, runs[key, t], side) for t in range(ctx.settings.trials)]
        numbers[key] = {k: [t[k] for t in trials] for k in trials[0] if k != "series"}
        panels[label] = trials[0]["series"]
        with Snapshots(model, skeleton) as shots:
            images[label] = shots.image(runs[key, 0].qpos[-1], "back", runs[key, 0].targets[-1])
    plots.bone_angles(panels, ctx.out / "ligaments_angles.png")
    ctx.figure(ctx.out / "ligaments_angles.png", "Clavicle, scapula and humerus rotation during the raise (trial 1).")
    plots.images_side_by_side(images, ctx.out / "ligaments_steady.png")
    ctx.figure(ctx.out / "ligaments_steady.png", "Steady state after the raise (trial 1), seen from behind.")
    return compared(numbers, (("with", "without"),)) | {
        "side": side, "trials": ctx.settings.trials, "oscillation_measure": (
            f"RMS about a least-squares line of the clavicle and scapula rotation angles (deg, combined) "
            f"from {RAISE_S + SETTLE_S:g} s to the end of the run")}


# --- 4. maximum force ---

def max_force_jobs(ctx: Context) -> dict[Hashable, Job]:
    side = ctx.skeleton("estimated").sides[0]
    return {(variant, trial): Job(f"max force {variant} {trial + 1}", variant, partial(semicircle_targets, side=side),
                                  ctx.settings.raise_s, seed=trial)
            for variant in FORCE_MODELS for trial in range(ctx.settings.trials)}


def max_force(ctx: Context, runs: Runs) -> dict[str, Any]:
    side = ctx.skeleton("estimated").sides[0]
    results, panels, images, numbers = {}, {}, {}, {}
    names: list[str] = []
    for variant in FORCE_MODELS:
        model, skeleton, _ = ctx.load(variant)
        arm = skeleton.arms[side]
        trial_runs = [runs[variant, t] for t in range(ctx.settings.trials)]
        ratios = np.array([tension_ratio(model, run, arm.muscles) for run in trial_runs])  # (trials, T, muscles)
        passive = np.array([passive_ratio(model, run, arm.muscles) for run in trial_runs])
        distances = [float(np.mean(replay(model, run.qpos[steady(run)],
                                          lambda d: skeleton.scapula_spine_distance(d, side)))) for run in trial_runs]
        with Snapshots(model, skeleton) as shots:
            images[variant] = shots.image(trial_runs[0].qpos[-1], "back", trial_runs[0].targets[-1])
        names = [model.actuator(i).name for i in arm.muscles]
        mean, std = ratios.mean(axis=0), ratios.std(axis=0, ddof=1) if len(ratios) > 1 else np.zeros(ratios.shape[1:])
        panels[FORCE_LABELS[variant]] = (trial_runs[0].times, mean, std)
        peak_at = mean.argmax(axis=0)
        at_peak = (peak_at, np.arange(len(names)))
        passive_at_peak = passive.mean(axis=0)[at_peak]
        active_at_peak = mean[at_peak] - passive_at_peak
        over_1 = [n for n, p in zip(names, mean.max(axis=0)) if p > 1.0]
        trial_peaks = ratios.max(axis=1)  # (trials, muscles)
        results[variant] = {
            "muscles_over_1": over_1,
            # the mean ratio at its peak split into MuJoCo's active (gain * act) and passive (bias) parts
            "peak_active_ratio_by_muscle": dict(zip(names, map(float, active_at_peak))),
            "peak_passive_ratio_by_muscle": dict(zip(names, map(float, passive_at_peak))),
            "over_1_carried_by": {n: "passive" if p >= a else "active"
                                  for n, a, p in zip(names, active_at_peak, passive_at_peak) if n in over_1},
            "passive_over_1": [n for n, p in zip(names, passive_at_peak) if p > 1.0],
            "peak_ratio_by_muscle": dict(zip(names, map(float, mean.max(axis=0)))),
            # spread over trials at the time of the mean's peak: the paper's band there
            "peak_ratio_by_muscle_std": dict(zip(names, map(float, std[peak_at, np.arange(len(names))]))),
            "fmax_by_muscle_n": dict(zip(names, map(float, muscle_fmax(model, arm.muscles)))),
        }
        numbers[variant] = {"scapula_spine_distance_m": distances,
                            **{f"trial_peak_ratio.{n}": list(map(float, trial_peaks[:, k])) for k, n in enumerate(names)}}
    stats_by_variant = compared(numbers, FORCE_PAIRS)
    for variant, summary in stats_by_variant.items():
        results[variant] |= {key: value for key, value in summary.items()
                             if key.startswith("scapula_spine_distance_m") or key == "p_against"}
        for suffix in ("", "_std", "_p"):
            per_muscle = {n: summary[f"trial_peak_ratio.{n}{suffix}"] for n in names
                          if f"trial_peak_ratio.{n}{suffix}" in summary}
            if per_muscle:
                results[variant][f"trial_peak_ratio_by_muscle{suffix}"] = per_muscle
        results[variant]["trials"] = {"scapula_spine_distance_m": numbers[variant]["scapula_spine_distance_m"]}
    plots.tension_heatmap(panels, names, ctx.out / "max_force_tension.png")
    ctx.figure(ctx.out / "max_force_tension.png",
               f"Tension / Fmax per muscle, mean over {ctx.settings.trials} trials (red: above Fmax).")
    plots.tension_grid(panels, names, ctx.out / "max_force_tension_grid.png")
    ctx.figure(ctx.out / "max_force_tension_grid.png", "The same per muscle, every Fmax model overlaid.")
    plots.images_side_by_side(images, ctx.out / "max_force_steady.png")
    ctx.figure(ctx.out / "max_force_steady.png", "Steady state after the raise (trial 1), seen from behind.")
    return results | {"trials": ctx.settings.trials, "side": side, "models": list(FORCE_MODELS),
                      "pairs": [list(p) for p in FORCE_PAIRS]}


# --- 5. scapulohumeral rhythm ---

def rhythm_jobs(ctx: Context) -> dict[Hashable, Job]:
    side = ctx.skeleton("estimated").sides[0]
    seconds = ctx.settings.rhythm_raise_s
    return {(plane, key, trial): Job(f"rhythm {plane} {key} {trial + 1}", variant,
                                     partial(raise_targets, side=side, direction=plane, seconds=seconds),
                                     seconds + ctx.settings.rhythm_hold_s, seed=trial)
            for plane in RHYTHM_PLANES for key, variant in LIGAMENT_CONDITIONS.items()
            for trial in range(ctx.settings.trials)}


def _per_elevation(trials: dict[str, list[dict[str, float]]]) -> dict[str, Any]:
    """{with: {30: mean..}, with_std: {..}, without: .., without_std: .., p: {..}} from per-trial {30: value..}."""
    elevations = list(trials["with"][0])
    out: dict[str, Any] = {}
    for key, values in trials.items():
        summary = {e: stats.mean_sd([v[e] for v in values]) for e in elevations}
        out[key] = {e: m for e, (m, _) in summary.items()}
        out[f"{key}_std"] = {e: s for e, (_, s) in summary.items()}
    out["p"] = {e: stats.welch_p([v[e] for v in trials["with"]], [v[e] for v in trials["without"]])
                for e in elevations}
    return out


def _scalar(trials: dict[str, list[float]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, values in trials.items():
        out[key], out[f"{key}_std"] = stats.mean_sd(values)
        out[f"{key}_n"] = int(np.isfinite(np.asarray(values, dtype=float)).sum())  # trials that gave a number
    return out | {"p": stats.welch_p(trials["with"], trials["without"])}


def scapula_on_thorax(model: mujoco.MjModel, report: Report, variant: str, side: str,
                      depths_mm: list[dict[str, float]]) -> dict[str, Any]:
    """What of the scapula can touch the thorax in `variant`'s compiled model, and the deepest the scapula mesh
    went into the rib hull over the runs' penetration summaries `depths_mm` (None when there are none)."""
    touch = scapulothoracic(model, report, side)
    depths = [run[touch.body] for run in depths_mm if touch.body in run]
    return {"model": variant, "scapula": touch.body, "thorax": touch.other, "geoms": list(touch.geoms),
            "against": list(touch.against), "frictionless": touch.frictionless,
            "ligaments": len({band.ligament for band in report.ligaments if band.side == side}),
            "deepest_scapula_mm": max(depths) if depths else None}


def scapulohumeral_rhythm(ctx: Context, runs: Runs) -> dict[str, Any]:
    side = ctx.skeleton("estimated").sides[0]
    results: dict[str, Any] = {}
    for plane in RHYTHM_PLANES:
        reference = rhythm.reference_rhythm(plane)
        per_trial: dict[str, list[dict[str, Any]]] = {}
        for key, variant in LIGAMENT_CONDITIONS.items():
            model, skeleton, _ = ctx.load(variant)
            per_trial[key] = [rhythm.trial_rhythm(rhythm.angle_series(model, skeleton,
                                                                      runs[plane, key, t].qpos[::REPLAY_EVERY], side))
                              for t in range(ctx.settings.trials)]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # grid points no trial reached: nan is the answer
            curves = {key: {name: (np.nanmean(np.array([t["curves"][name] for t in trials]), axis=0),
                                   np.nanstd(np.array([t["curves"][name] for t in trials]), axis=0, ddof=1)
                                   if len(trials) > 1 else np.zeros(len(rhythm.GRID_DEG)))
                            for name in trials[0]["curves"]}
                      for key, trials in per_trial.items()}
        path = ctx.out / f"rhythm_{plane}.png"
        plots.rhythm_curves(rhythm.GRID_DEG, curves, reference["elevation_deg"], reference["curves"], path,
                            f"{plane.capitalize()}: ISB angles against humerothoracic elevation")
        ctx.figure(path, f"{plane.capitalize()}, side {side}: mean (line) and mean +- sd (band) over "
                         f"{ctx.settings.trials} trials with and without ligaments; dashed: Ludewig et al. 2009 "
                         "in-vivo means (no sd in the source). Scapular protraction and posterior tilt are drawn "
                         f"from the trials whose upward rotation has stayed more than {rhythm.LOCK_MARGIN_DEG:g}° "
                         "from the Y-X'-Z'' gimbal lock up to that elevation, and the GH axial rotation from those "
                         "whose X-Z'-Y'' flexion has (none: no line).")
        results[plane] = {
            "gh_st_ratio": _scalar({k: [t["gh_st_ratio"] for t in v] for k, v in per_trial.items()})
            | {"in_vivo": reference["gh_st_ratio"]},
            **{key: _scalar({k: [t[key] for t in v] for k, v in per_trial.items()})
               | ({"in_vivo": reference[key]} if key in reference else {})
               for key in ("max_elevation_deg", "gh_change_deg", "st_change_deg", "gh_axial_change_deg")},
            **{metric: _per_elevation({k: [t["at"][metric] for t in v] for k, v in per_trial.items()})
               | {"in_vivo": reference["at"][metric]} for metric in rhythm.METRIC_ANGLES},
            "near_lock": {metric: {k: {e: sum(t["near_lock"][metric][e] for t in v) for e in v[0]["near_lock"][metric]}
                                   for k, v in per_trial.items()} for metric in rhythm.LOCKED_BY}
            | {"margin_deg": rhythm.LOCK_MARGIN_DEG},
            "trials_run": ctx.settings.trials,
            "trials": {k: [{key: value for key, value in t.items() if key != "curves"} for t in v]
                       for k, v in per_trial.items()},
        }
    data = rhythm.reference()
    results["scapulothoracic"] = {}
    for key, variant in LIGAMENT_CONDITIONS.items():
        model, _, report = ctx.load(variant)
        measured = [ctx.penetration_mm[job] for job in (("rhythm", (plane, key, t)) for plane in RHYTHM_PLANES
                                                        for t in range(ctx.settings.trials))
                    if job in ctx.penetration_mm]
        results["scapulothoracic"][key] = scapula_on_thorax(model, report, variant, side, measured)
    model, skeleton, _ = ctx.load("estimated")
    joints = [model.body_jntadr[body] for body in skeleton.arms[side].bodies.values()]
    ranges = {model.joint(j).name: math.degrees(model.jnt_range[j, 1]) for j in joints
              if j >= 0 and model.jnt_type[j] == mujoco.mjtJoint.mjJNT_BALL and model.jnt_limited[j]}
    # Only limited ball joints are listed; none means the ligaments alone bound the girdle.
    rest = reference_data(model, ctx.load("estimated")[2].reference_key)  # positions computed
    thorax = skeleton.thorax_rotation(rest)
    return results | {"side": side, "joint_range_deg": ranges, "trials": ctx.settings.trials,
                      "thorax_in_world": thorax.tolist(),
                      "tip_off_long_axis_mm": 1000.0 * rhythm.tip_off_long_axis_m(skeleton, rest, side),
                      "raise_s": ctx.settings.rhythm_raise_s,
                      "hold_s": ctx.settings.rhythm_hold_s,
                      "ratio_between_deg": [rhythm.RATIO_FROM_DEG, rhythm.RATIO_TO_DEG],
                      "in_vivo_source": {k: data[k] for k in ("citation", "method", "data_source", "values",
                                                              "sign_conversion")}}


@dataclass(frozen=True)
class Experiment:
    models: tuple[str, ...]  # model keys it runs
    jobs: Callable[[Context], dict[Hashable, Job]]
    summarise: Callable[[Context, Runs], dict[str, Any]]


EXPERIMENTS: dict[str, Experiment] = {
    "tracking": Experiment(("estimated",), tracking_jobs, tracking),
    "rom_deg": Experiment(("estimated",), rom_jobs, range_of_motion),
    "ligaments": Experiment(tuple(LIGAMENT_CONDITIONS.values()), ligament_jobs, ligaments),
    "max_force": Experiment(FORCE_MODELS, max_force_jobs, max_force),
    "rhythm": Experiment(tuple(LIGAMENT_CONDITIONS.values()), rhythm_jobs, scapulohumeral_rhythm),
}


PENETRATION_GOAL_MM = 5.0  # issue 9: no scapula or humerus vertex deeper than this inside the rib hull


def run_penetration(model: mujoco.MjModel, report: Report, run: Run) -> dict[str, float]:
    """Deepest reach (mm) of each scapula and humerus mesh into the rib hull over the run's poses."""
    data = reference_data(model, report.reference_key)
    meter = PenetrationMeter.of(model, data, report)
    replay(model, run.qpos[::REPLAY_EVERY], lambda d: meter.measure(model, d))
    return meter.summary()


def penetration(ctx: Context, jobs: dict[Hashable, Job], outcomes: dict[Hashable, Outcome]) -> dict[str, Any]:
    """Rib-hull penetration of every run (shoulder_runtime.contact), worst run and bone first."""
    by_run: dict[str, dict[str, float]] = {}
    for key, outcome in outcomes.items():
        model, _, report = ctx.load(jobs[key].model)
        ctx.penetration_mm[key] = run_penetration(model, report, outcome.run)
        by_run[f"{jobs[key].label} ({jobs[key].model})"] = ctx.penetration_mm[key]
    deepest = {run: max(bones.values(), default=0.0) for run, bones in by_run.items()}
    by_bone: dict[str, float] = {}
    for bones in by_run.values():
        for bone, depth in bones.items():
            by_bone[bone] = max(by_bone.get(bone, 0.0), depth)
    worst = max(deepest, key=deepest.get, default=None)
    return {"goal_mm": PENETRATION_GOAL_MM, "max_mm": deepest.get(worst, 0.0), "worst_run": worst,
            "within_goal": all(d < PENETRATION_GOAL_MM for d in deepest.values()),
            "by_bone_mm": by_bone, "by_run_mm": by_run, "every_steps": REPLAY_EVERY,
            "measure": "depth of scapula and humerus mesh vertices inside the convex hull of the rib-cage mesh "
                       "(the root bone's first mesh)"}


def ligament_loads(ctx: Context, jobs: dict[Hashable, Job], outcomes: dict[Hashable, Outcome]) -> dict[str, Any]:
    """Each ligament band's largest strain past slack and tension over every run of a model with ligaments
    (experiments.ligament_load), its worst run and the failure strain it is read against."""
    by_run: dict[str, dict[str, ligament_load.BandLoad]] = {}
    ligament_of: dict[str, str] = {}
    for key, outcome in outcomes.items():
        model, _, report = ctx.load(jobs[key].model)
        if report.ligaments:
            by_run[f"{jobs[key].label} ({jobs[key].model})"] = ligament_load.band_loads(
                model, report, outcome.run.qpos[::REPLAY_EVERY])
            ligament_of |= {band.name: band.ligament for band in report.ligaments}
    return ligament_load.summary(ligament_of, by_run) | {"every_steps": REPLAY_EVERY}


def export_run(ctx: Context, job: Job, outcome: Outcome) -> None:
    """The run's motion in <out>/export/<label>/; every run starts from the reference keyframe."""
    model, _, report = ctx.load(job.model)
    name = job.label.replace(" ", "_")
    initial_act = reference_data(model, report.reference_key).act.copy()
    export_motion(model, report, Motion.of_run(outcome.run, initial_act), ctx.out / "export" / name, stem=name)


def experiment_planner(settings: Settings) -> PlannerConfig:
    """TRIAL_PLANNER with the settings' overrides; each job sets its trial's seed."""
    return PlannerConfig(**(TRIAL_PLANNER | settings.planner))


def trial_planner_note(planner: PlannerConfig) -> str:
    """The planner every run uses, and what makes one trial differ from another."""
    noise = (f"{planner.explore} noisy trials (sd {planner.noise}) beside the line search" if planner.method == "gradient"
             else f"sampling noise sd {planner.noise}")
    return f"{describe(planner)}, {noise}, seeded per trial (seed = trial index)"


def run_all(ctx: Context, only: list[str]) -> dict[str, Any]:
    start = time.perf_counter()
    planner = planner_for(ctx.planner, ctx.workers)
    settings = dataclasses.asdict(ctx.settings) | {"trial_planner": trial_planner_note(planner)}
    metrics: dict[str, Any] = {"settings": settings, "planner": dataclasses.asdict(planner),
                               "workers": ctx.workers, "models": {k: str(v) for k, v in ctx.models.items()}}
    jobs = {(name, key): job for name in only for key, job in EXPERIMENTS[name].jobs(ctx).items()}
    outcomes = run_jobs(jobs, ctx.models, ctx.planner, ctx.workers)
    for key, outcome in outcomes.items():
        ctx.warnings.extend(outcome.warnings)
        ctx.simulated_s += outcome.run.seconds
        ctx.wall_s += outcome.run.wall_s
        if ctx.export:
            export_run(ctx, jobs[key], outcome)
    metrics["mpc_wall_s"] = time.perf_counter() - start
    metrics["penetration"] = penetration(ctx, jobs, outcomes)
    metrics["ligament_load"] = ligament_loads(ctx, jobs, outcomes)
    for name in only:
        ctx.section = name
        runs = {key: outcome.run for (experiment, key), outcome in outcomes.items() if experiment == name}
        metrics[name] = EXPERIMENTS[name].summarise(ctx, runs)
    metrics["runtime_s"] = time.perf_counter() - start
    metrics["overall_realtime_factor"] = ctx.simulated_s / ctx.wall_s if ctx.wall_s else None
    metrics["warnings"] = ctx.warnings
    return metrics


def finite_or_none(value: Any) -> Any:
    """metrics with every nan / inf float as None (JSON has no NaN); tuples become lists."""
    if isinstance(value, dict):
        return {k: finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, np.ndarray):
        return finite_or_none(value.tolist())
    return value


def main(argv: list[str] | None = None) -> int:
    parser = console.parser("shoulder-experiments", __doc__)
    parser.add_argument("--out", type=Path, default=Path("out/experiments"),
                        help="output folder (default out/experiments)")
    parser.add_argument("--models", type=Path, default=Path("out"),
                        help="folder of the compiled models (default out)")
    parser.add_argument("--stem", default="shoulder",
                        help="model file stem: " + ", ".join(f.format(stem="<stem>") for f in MODEL_FILES.values())
                        + ", the variants of `shoulder-build` (default shoulder)")
    size = parser.add_mutually_exclusive_group()
    size.add_argument("--quick", action="store_true", help="fewer trials and shorter runs")
    size.add_argument("--smoke", action="store_true", help="tiny runs for tests: every output, meaningless numbers")
    parser.add_argument("--only", nargs="+", choices=list(EXPERIMENTS), default=list(EXPERIMENTS),
                        help="run only these experiments (default all)")
    parser.add_argument("--export", action="store_true",
                        help="also write every run's motion to <out>/export/<run>/ (.mot, .sto, .csv, keyframes)")
    parser.add_argument("--workers", type=int, default=default_workers(),
                        help="worker processes for the independent MPC runs (default: the number of cores, "
                             f"{default_workers()} here)")
    args = parser.parse_args(argv)
    if args.workers < 1:
        print("shoulder-experiments: --workers must be at least 1", file=sys.stderr)
        return 2
    needed = sorted({key for name in args.only for key in EXPERIMENTS[name].models})
    models = {key: args.models / MODEL_FILES[key].format(stem=args.stem) for key in needed}
    missing = [str(p) for p in models.values() if not p.is_file()]
    if missing:
        print(f"shoulder-experiments: models not found: {', '.join(missing)} (run `make models`)", file=sys.stderr)
        return 2
    settings = SMOKE if args.smoke else QUICK if args.quick else FULL
    args.out.mkdir(parents=True, exist_ok=True)
    ctx = Context(args.out, models, settings, experiment_planner(settings), args.workers, export=args.export)
    try:
        for key in models:  # every report read here: a bad one is an input error before any run
            ctx.load(key)
        metrics = finite_or_none(run_all(ctx, args.only))
    except InputError as err:
        print(f"shoulder-experiments: {err}", file=sys.stderr)
        return 2
    (args.out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    write_report(args.out / "report.md", metrics, ctx.figures)
    print(f"{settings.name} run: {metrics['runtime_s']:.0f} s with {args.workers} workers; "
          f"metrics, figures and report.md in {args.out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
