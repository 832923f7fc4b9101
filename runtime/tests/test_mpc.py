"""The MPC controller and the experiments CLI.

They run on out/shoulder*.xml when it is built (`make test` builds it
first) and on the small two-sided stand-in (tests/standin.py) otherwise,
always with short runs.
"""

from __future__ import annotations

import json
import math
from functools import partial
from pathlib import Path

import mujoco
import numpy as np
import pytest

from controller import loaded
from shoulder_runtime.anatomy import isb
from shoulder_runtime.control import cli as mpc
from shoulder_runtime.control import bench, trajectories
from shoulder_runtime.control.closed_loop import UnreachableTargetWarning, simulate
from shoulder_runtime.control.metrics import replay
from shoulder_runtime.control.planner import METHODS, Planner, PlannerConfig, interpolation_weights, load_model
from shoulder_runtime.experiments import cli as experiments
from shoulder_runtime.experiments.jobs import Job, execute
from shoulder_runtime.experiments.rhythm import reference as ludewig_reference
from shoulder_runtime.model.index import reference_data
from shoulder_runtime.model.report import report_beside
from shoulder_runtime.model.skeleton import Skeleton, angle_from_down_deg

# Runs here are too short to settle; the end-of-run "not reached" note is expected.
pytestmark = pytest.mark.filterwarnings("ignore:.*ended .* from its target:UserWarning")


@pytest.mark.parametrize("kind", ["zero", "linear"])
def test_interpolation_weights_are_a_partition_of_unity_and_hold_at_the_ends(kind: str) -> None:
    knots = np.array([0.0, 0.1, 0.2])
    weights = interpolation_weights(np.array([-0.05, 0.0, 0.05, 0.1, 0.19, 0.3]), knots, kind)
    assert np.allclose(weights.sum(axis=1), 1.0)
    assert np.array_equal(weights[0], [1, 0, 0]) and np.array_equal(weights[-1], [0, 0, 1])
    expected = [0.5, 0.5, 0.0] if kind == "linear" else [1.0, 0.0, 0.0]
    assert np.allclose(weights[2], expected)


def test_arms_are_independent_until_a_tendon_crosses_the_midline(models: dict[str, Path]) -> None:
    model, skeleton, _ = loaded(models["default"])
    assert skeleton.independent_arms(model)
    report = report_beside(models["default"])
    spec = mujoco.MjSpec.from_file(str(models["default"]))
    tendon = spec.add_tendon(name="across")
    for side in report.sides:
        tendon.wrap_site(side.end_effector)
    coupled = spec.compile()
    assert not Skeleton.of(coupled, report).independent_arms(coupled)


def test_mpc_halves_the_distance_to_a_reachable_target_within_one_second(models: dict[str, Path]) -> None:
    model, skeleton, data = loaded(models["default"])
    run = simulate(model, skeleton, data, PlannerConfig(), bench.static_targets(skeleton, data, "r"), 1.0)
    errors = run.errors[:, skeleton.sides.index("r")]
    assert errors.min() <= 0.5 * errors[0], f"start {errors[0]:.3f} m, best {errors.min():.3f} m"
    assert errors[-1] <= 0.5 * errors[0], f"start {errors[0]:.3f} m, at 1 s {errors[-1]:.3f} m"


def test_same_seed_gives_the_same_trajectory_and_only_sampling_depends_on_it(models: dict[str, Path]) -> None:
    model, skeleton, _ = loaded(models["default"])
    key = report_beside(models["default"]).reference_key

    def qpos(method: str, seed: int, explore: int = 0) -> np.ndarray:
        data = reference_data(model, key)
        # Exploring copies with small noise: near the nominal, one of them beats the line search now and
        # then; at the default noise none did once serratus became three strands. With the bone contacts
        # none does within 0.1 s (seeds 7 and 8, with rollouts colliding as the plant or capped): the
        # first differs at step 52, so exploring runs go 0.2 s.
        noise = 0.01 if explore else PlannerConfig.noise
        config = PlannerConfig(method=method, seed=seed, samples=8, explore=explore, noise=noise)
        seconds = 0.2 if explore else 0.1
        return simulate(model, skeleton, data, config, trajectories.semicircle(skeleton, data, ["r"]), seconds).qpos

    first = qpos("mppi", 7)
    assert np.array_equal(first, qpos("mppi", 7))
    assert not np.array_equal(first, qpos("mppi", 8))
    assert np.array_equal(qpos("gradient", 7), qpos("gradient", 8))
    assert not np.array_equal(qpos("gradient", 7, explore=4), qpos("gradient", 8, explore=4))


def test_experiment_trials_differ_by_seed_and_repeat_with_it(models: dict[str, Path]) -> None:
    """The experiments' planner is stochastic per trial: two seeds are two samples (an sd, a Welch p),
    not one deterministic run twice. A noisy trial must first beat the line search, so the runs part
    some way into the raise (0.6-0.7 s on out/shoulder.xml), not at once: hence a 1 s run."""
    side = loaded(models["default"])[1].sides[0]
    config = experiments.experiment_planner(experiments.SMOKE)

    def qpos(seed: int) -> np.ndarray:
        job = Job("trial", "estimated", partial(experiments.semicircle_targets, side=side), 1.0, seed=seed)
        return execute(job, {"estimated": models["default"]}, config).run.qpos

    first = qpos(0)
    assert not np.array_equal(first, qpos(1))
    assert np.array_equal(first, qpos(0))


def test_rom_runs_hold_the_last_stage_longer_and_settle_over_each_holds_last_share() -> None:
    assert experiments.rom_stage_bounds(3, 0.5, 1.5) == [(0.0, 0.5), (0.5, 1.0), (1.0, 2.5)]
    times = np.arange(0.0, 2.5, 0.002)
    windows = experiments.rom_settled_windows(times, 3, 0.5, 1.5)
    share = experiments.ROM_SETTLED_SHARE
    for (start, end), settled in zip(experiments.rom_stage_bounds(3, 0.5, 1.5), windows):
        inside = times[settled]
        assert inside.min() == pytest.approx(end - share * (end - start), abs=0.002) and inside.max() < end
    side = "r"
    job = experiments.rom_job(side, "flexion", (30.0, 60.0), experiments.QUICK, "shoulder", seed=3)
    assert job.seconds == pytest.approx(experiments.QUICK.rom_hold_s + experiments.QUICK.rom_final_hold_s)
    assert job.seed == 3 and job.label == "rom shoulder flexion 4"


@pytest.mark.parametrize("method", METHODS)
def test_every_planner_method_runs_and_moves_toward_the_target(models: dict[str, Path], method: str) -> None:
    model, skeleton, data = loaded(models["default"])
    targets = bench.static_targets(skeleton, data, "r")
    run = simulate(model, skeleton, data, PlannerConfig(method=method, samples=16), targets, 0.3)
    errors = run.errors[:, skeleton.sides.index("r")]
    assert np.all(np.isfinite(run.qpos)) and errors[-1] < errors[0]


def test_unreachable_target_warns_and_stays_finite_and_bounded(models: dict[str, Path]) -> None:
    model, skeleton, data = loaded(models["default"])
    far = skeleton.shoulder(data, "r") + skeleton.thorax_rotation(data) @ np.array([2.0, 0.0, 0.0])
    targets = trajectories.combine(skeleton, trajectories.held(skeleton, data) | {"r": trajectories.fixed(far)})
    with pytest.warns(UnreachableTargetWarning, match="beyond the arm's reach"):
        run = simulate(model, skeleton, data, PlannerConfig(samples=8), targets, 0.3)
    assert np.all(np.isfinite(run.qpos)) and np.all(np.isfinite(run.errors))
    assert run.errors[:, skeleton.sides.index("r")].max() <= run.errors[0, skeleton.sides.index("r")] + 0.1


def test_cli_prints_error_and_realtime_factor(models: dict[str, Path], tmp_path: Path,
                                              capsys: pytest.CaptureFixture) -> None:
    summary = tmp_path / "mpc.json"
    code = mpc.main([str(models["default"]), "--seconds", "0.1", "--samples", "8", "--json", str(summary)])
    assert code == 0
    out = capsys.readouterr().out
    assert "realtime factor" in out and "side r (moving)" in out
    numbers = json.loads(summary.read_text())
    assert numbers["realtime_factor"] > 0 and math.isfinite(numbers["sides"]["r"]["final_error_m"])


def test_cli_without_model_is_unusable_input(tmp_path: Path) -> None:
    assert mpc.main([str(tmp_path / "absent.xml")]) == 2


def test_experiments_reject_no_workers_and_missing_models_as_input(models: dict[str, Path], tmp_path: Path) -> None:
    folder, stem = models["default"].parent, models["default"].stem
    assert experiments.main(["--smoke", "--models", str(folder), "--stem", stem, "--workers", "0",
                             "--out", str(tmp_path)]) == 2
    assert experiments.main(["--smoke", "--models", str(tmp_path), "--out", str(tmp_path / "out")]) == 2
    assert not (tmp_path / "out").exists()


METRIC_KEYS = [
    "tracking.rms_error_m", "tracking.final_error_m", "tracking.realtime_factor",
    # the ROM of both target protocols, and which one the goal is judged on
    *(f"rom_deg.{protocol}.{direction}{part}" for protocol in ("fixed", "shoulder")
      for direction in ("abduction", "flexion", "extension") for part in ("", "_std", "_trials")),
    "rom_deg.trials",
    "rom_deg.judged_on", "rom_deg.judged_because", "rom_deg.hold_s", "rom_deg.final_hold_s",
    "ligaments.with.scapula_spine_distance_m", "ligaments.without.scapula_spine_distance_m",
    "ligaments.with.oscillation_deg", "ligaments.without.oscillation_deg",
    "max_force.estimated.muscles_over_1", "max_force.averaged.muscles_over_1",
    "max_force.estimated.peak_ratio_by_muscle", "max_force.averaged.peak_ratio_by_muscle",
    # statistics over trials: sd beside every compared number, Welch p on the second condition
    "ligaments.with.scapula_spine_distance_m_std", "ligaments.without.scapula_spine_distance_m_p",
    "ligaments.without.oscillation_deg_std", "ligaments.without.oscillation_deg_p",
    "max_force.averaged.scapula_spine_distance_m_std", "max_force.averaged.scapula_spine_distance_m_p",
    "max_force.averaged.trial_peak_ratio_by_muscle_p",
    # experiment 4 on four Fmax models, each tension split into active and passive parts
    *(f"max_force.{model}.{key}" for model in ("estimated", "averaged", "paper_emf", "paper_amf")
      for key in ("muscles_over_1", "peak_ratio_by_muscle", "scapula_spine_distance_m",
                  "scapula_spine_distance_m_std", "peak_active_ratio_by_muscle", "peak_passive_ratio_by_muscle",
                  "over_1_carried_by", "passive_over_1", "fmax_by_muscle_n")),
    "max_force.paper_amf.scapula_spine_distance_m_p", "max_force.paper_amf.trial_peak_ratio_by_muscle_p",
    "max_force.paper_emf.scapula_spine_distance_m_p",
    *(f"rhythm.{plane}.{key}.{part}" for plane in ("abduction", "flexion")
      for key in ("gh_st_ratio", "upward_rotation_deg", "posterior_tilt_deg", "clavicle_elevation_deg",
                  "gh_xzy_axial_rotation_deg", "gh_axial_change_deg")
      for part in ("with", "with_std", "without", "without_std", "p", "in_vivo")),
    # what holds the scapula on the ribs, per condition, and where the tilt was read near gimbal lock
    *(f"rhythm.scapulothoracic.{c}.{key}" for c in ("with", "without")
      for key in ("geoms", "against", "frictionless", "ligaments", "deepest_scapula_mm")),
    *(f"rhythm.{plane}.near_lock.{key}.{c}" for plane in ("abduction", "flexion") for c in ("with", "without")
      for key in ("posterior_tilt_deg", "gh_xzy_axial_rotation_deg")),
    "rhythm.thorax_in_world", "rhythm.tip_off_long_axis_mm",
    # every band of the runs with ligaments, its worst run, and the failure strain it is read against
    *(f"ligament_load.{key}" for key in ("bands", "over_failure_strain", "failure_strain", "failure_source",
                                         "every_steps")),
]


def test_experiments_write_every_metric_figure_and_the_report(models: dict[str, Path], tmp_path: Path) -> None:
    folder, stem = models["default"].parent, models["default"].stem
    assert experiments.main(["--smoke", "--models", str(folder), "--stem", stem, "--out", str(tmp_path)]) == 0
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    for key in METRIC_KEYS:
        value = metrics
        for part in key.split("."):
            assert part in value, f"metrics.json lacks {key}"
            value = value[part]
    for plane in ("abduction", "flexion"):  # computed from the runs: finite wherever the arm got there
        rhythm = metrics["rhythm"][plane]
        assert rhythm["max_elevation_deg"]["with"] > 0 and rhythm["max_elevation_deg"]["without"] > 0
        reached = [e for e in ("30", "60", "90", "120") if rhythm["max_elevation_deg"]["with"] >= float(e)]
        assert all(isinstance(rhythm["upward_rotation_deg"]["with"][e], float) for e in reached)
        assert sorted(rhythm["upward_rotation_deg"]["with"]) == ["120", "30", "60", "90"]
    assert metrics["rom_deg"]["judged_on"] in experiments.ROM_PROTOCOLS
    for protocol in experiments.ROM_PROTOCOLS:
        rom = metrics["rom_deg"][protocol]
        for direction in rom["stages"]:  # the ROM is the trials' mean, each trial's its highest settled stage
            trials = rom[f"{direction}_trials"]
            assert len(trials) == experiments.SMOKE.trials and rom[direction] == pytest.approx(np.mean(trials))
            tops = rom[f"{direction}_top"]  # each trial's most elevated stage and its posture
            assert [t["settled_deg"] for t in tops] == pytest.approx(trials)
            assert [t["trial"] for t in tops] == list(range(1, len(trials) + 1))
            assert all(isinstance(t["st_upward_rotation_deg"], float) for t in tops)
        assert max(s["settled_deg"] for s in rom["stages"]["flexion"]) == rom["flexion_trials"][0]
        for stages in rom["stages"].values():  # what each stage's elevation is made of
            for stage in stages:
                assert stage["tip_error_m"] >= 0.0 and len(stage["gh_centre_shift_m"]) == 3
                assert all(isinstance(stage[f"{name}_deg"], float) for name in experiments.ROM_POSTURE_ANGLES)
                assert isinstance(stage["sc_retraction_from_start_deg"], float)
                # NaN (None) only where the long axis swung past the limit since rest (anatomy.isb)
                axial, swing = stage["gh_axial_rotation_since_rest_deg"], stage["gh_swing_since_rest_deg"]
                assert 0.0 <= swing <= 180.0 and (isinstance(axial, float) or swing >= isb.AXIAL_SWING_LIMIT_DEG)
        balance = rom["gh_balance"]  # the GH torques at each direction's most elevated stage
        assert sorted(balance) == sorted(rom["stages"])
        for b in balance.values():
            assert math.isfinite(b["elevator_capacity_nm"]) and b["gravity_nm"] < 0.0
            assert all(row["capacity_n"] > 0.0 for row in b["muscles"].values())
            assert set(b["saturated_elevators"]) <= set(b["muscles"])
    # shoulder-relative targets keep one arm length from the GH centre along the stage's direction: the arm
    # points at them at the stage's angle wherever the shoulder went (the fixed ones fall behind a moved one)
    for stages in metrics["rom_deg"]["shoulder"]["stages"].values():
        for stage in stages:
            assert stage["target_elevation_from_gh_deg"] == pytest.approx(stage["target_deg"], abs=0.5)
    report = (tmp_path / "report.md").read_text()
    protocols = len(experiments.ROM_PROTOCOLS)
    assert report.count("| direction | stage target (deg) | muscles (MPC) |") == protocols  # one per protocol
    assert report.count("scapulothoracic contact keeps the scapula out of the rib cage") == 2  # both conditions have it
    assert report.count("| abduction | 90 deg |") == protocols  # the posture tables' rows of the smoke run's stage
    assert report.count("Each trial's most elevated stage") == protocols  # and every trial's top stage
    in_vivo = ludewig_reference()  # beside them the scapula's in vivo upward rotation at Ludewig's highest elevation
    assert report.count("For comparison: in vivo the scapula is rotated upward") == protocols
    for plane, curves in in_vivo["planes"].items():
        assert f"{curves['st_upward_rotation'][-1]:.1f} deg in {plane}" in report
    assert f"judged on the `{metrics['rom_deg']['judged_on']}` targets" in report
    figures = sorted(tmp_path.glob("*.png"))
    assert len(figures) >= 8
    for figure in figures:
        assert f"]({figure.name})" in report, f"report.md does not show {figure.name}"


def _sc_elevated(path: Path):
    """(model, report, skeleton, side, poser, qpos): 10 rest poses, then 10 with the clavicle elevated 20 deg."""
    from shoulder_runtime.anatomy.frames import axis_in_thorax
    from shoulder_runtime.anatomy.moment_arms import GlenohumeralPoser

    report = report_beside(path)
    model = load_model(path, report)
    skeleton = Skeleton.of(model, report)
    side = skeleton.sides[0]
    poser = GlenohumeralPoser(model, report, side)
    rest = poser.reference.copy()
    poser.rotate("sternoclavicular", axis_in_thorax("abduction_adduction", poser.lateral), math.radians(20.0))
    return model, report, skeleton, side, poser, np.array([rest] * 10 + [poser.data.qpos.copy()] * 10)


def test_rom_stage_posture_reads_the_targets_elevation_from_the_moved_gh_centre(models: dict[str, Path]) -> None:
    """A target on the humerus's own axis reads the arm's elevation, and one straight above the GH centre reads
    180 deg, wherever the clavicle has carried the shoulder."""
    from shoulder_runtime.control.closed_loop import Run

    model, _, skeleton, side, _, qpos = _sc_elevated(models["default"])
    k = skeleton.sides.index(side)
    frames = replay(model, qpos, lambda d: (skeleton.shoulder(d, side).copy(), skeleton.tip(d, side).copy(),
                                            skeleton.thorax_rotation(d)[:, 1].copy(), skeleton.elevation_deg(d, side)))
    lifted = np.arange(len(qpos)) >= 10
    for target_of, expected in ((lambda gh, tip, up: gh + 2.0 * (tip - gh), frames[-1][3]),
                                (lambda gh, tip, up: gh + 0.2 * up, 180.0)):
        tips = np.zeros((len(qpos), len(skeleton.sides), 3))
        targets = tips.copy()
        for i, (gh, tip, up, _) in enumerate(frames):
            tips[i, k], targets[i, k] = tip, target_of(gh, tip, up)
        run = Run(np.arange(len(qpos)) * model.opt.timestep, tips, targets, np.zeros((len(qpos), model.nu)),
                  np.zeros((len(qpos), model.nu)), qpos, 1.0, 1.0, list(skeleton.sides))
        reach = experiments.settled_posture(model, skeleton, run, lifted, side)["target_elevation_from_gh_deg"]
        assert reach == pytest.approx(expected, abs=1e-6)
    assert frames[-1][3] > 5.0  # the lifted arm is not hanging straight down, so the first case can fail


def test_rom_stage_posture_measures_the_gh_centre_shift_and_the_tip_error(models: dict[str, Path]) -> None:
    """The ROM posture of a stage: SC elevation lifts the GH centre (shift 'up' > 0, about clavicle length x
    angle), and the tip error is the mean distance to the recorded targets over the stage's window."""
    from shoulder_runtime.anatomy.frames import axis_in_thorax
    from shoulder_runtime.anatomy.moment_arms import GlenohumeralPoser
    from shoulder_runtime.control.closed_loop import Run

    model, report, skeleton, side, poser, qpos = _sc_elevated(models["default"])
    rest = qpos[0]
    data = reference_data(model, report.reference_key)
    tips = np.stack([np.stack([skeleton.tip(data, s) for s in skeleton.sides])] * len(qpos))
    targets = tips + np.array([0.0, 0.0, 0.03])  # 3 cm above every tip
    run = Run(np.arange(len(qpos)) * model.opt.timestep, tips, targets, np.zeros((len(qpos), model.nu)),
              np.zeros((len(qpos), model.nu)), qpos, 1.0, 1.0, list(skeleton.sides))
    still = experiments.settled_posture(model, skeleton, run, np.arange(len(qpos)) < 10, side)
    lifted = experiments.settled_posture(model, skeleton, run, np.arange(len(qpos)) >= 10, side)
    assert still["tip_error_m"] == pytest.approx(0.03) and np.allclose(still["gh_centre_shift_m"], 0.0, atol=1e-12)
    anterior, up, lateral = lifted["gh_centre_shift_m"]
    mujoco.mj_kinematics(model, data)
    clavicle = np.linalg.norm(skeleton.shoulder(data, side) - data.xpos[poser.joints["sternoclavicular"].bodyid[0]])
    assert 0.2 * clavicle < up < math.radians(20.0) * clavicle * 1.01  # the GH centre rises on the clavicle's arc
    assert lifted["sc_elevation_deg"] > still["sc_elevation_deg"] + 10.0
    assert still["sc_retraction_from_start_deg"] == pytest.approx(0.0, abs=1e-9)
    back = GlenohumeralPoser(model, report, side)  # 20 deg of retraction about the thorax's vertical axis
    back.rotate("sternoclavicular", axis_in_thorax("axial_rotation", back.lateral), math.radians(-20.0))
    retracted = Run(run.times, tips, targets, run.ctrl, run.force, np.array([rest] * 10 + [back.data.qpos.copy()] * 10),
                    1.0, 1.0, list(skeleton.sides))
    assert experiments.settled_posture(model, skeleton, retracted, np.arange(len(qpos)) >= 10, side)[
        "sc_retraction_from_start_deg"] == pytest.approx(20.0, abs=1.0)


def test_rom_stage_posture_reads_the_humerus_axial_rotation_on_the_scapula_since_rest(models: dict[str, Path]
                                                                                      ) -> None:
    """The clavicle elevated 20 deg carries scapula and humerus together: no GH axial rotation. The humerus then
    turned 30 deg internally (about the thorax's vertical, a few degrees off its landmark long axis) reads about +30,
    externally about -30."""
    from shoulder_runtime.anatomy.frames import axis_in_thorax
    from shoulder_runtime.control.closed_loop import Run

    model, _, skeleton, side, poser, qpos = _sc_elevated(models["default"])
    lifted = np.arange(len(qpos)) >= 10
    blank = np.zeros((len(qpos), len(skeleton.sides), 3))

    def stage(poses: np.ndarray) -> dict[str, float]:
        run = Run(np.arange(len(poses)) * model.opt.timestep, blank, blank, np.zeros((len(poses), model.nu)),
                  np.zeros((len(poses), model.nu)), poses, 1.0, 1.0, list(skeleton.sides))
        return experiments.settled_posture(model, skeleton, run, lifted, side)

    carried = stage(qpos)
    assert carried["gh_axial_rotation_since_rest_deg"] == pytest.approx(0.0, abs=1e-6)
    assert carried["gh_swing_since_rest_deg"] == pytest.approx(0.0, abs=1e-4)
    internal = axis_in_thorax("axial_rotation", poser.lateral)
    for degrees in (30.0, -30.0):
        elevated = poser.data.qpos.copy()
        poser.rotate("glenohumeral", internal, math.radians(degrees))
        turned = stage(np.array([qpos[0]] * 10 + [poser.data.qpos.copy()] * 10))
        poser.data.qpos[:] = elevated
        axial = turned["gh_axial_rotation_since_rest_deg"]
        assert 0.85 * abs(degrees) <= math.copysign(1.0, degrees) * axial <= 1.05 * abs(degrees)


def test_shoulder_relative_target_moves_with_the_gh_centre_and_equals_the_fixed_one_at_rest(
        models: dict[str, Path]) -> None:
    """The ROM's shoulder-relative target is the fixed-arc one while the GH centre is where it started, moves by d
    when the GH centre moves by d (here 20 deg of clavicle elevation), and stays one arm length from it along the
    stage's direction; the fixed-arc target does not move."""
    model, report, skeleton, side, _, qpos = _sc_elevated(models["default"])
    k = skeleton.sides.index(side)
    data = reference_data(model, report.reference_key)
    mujoco.mj_kinematics(model, data)
    build = partial(experiments.stepped_targets, skeleton, data, side=side, direction="abduction",
                    angles=(60.0, 120.0), hold_s=0.5)
    fixed, shoulder = build(protocol="fixed"), build(protocol="shoulder")
    times = np.array([0.1, 0.7])
    start = np.array([skeleton.shoulder(data, s) for s in skeleton.sides])
    lifted = replay(model, qpos[-1:], lambda d: np.array([skeleton.shoulder(d, s) for s in skeleton.sides]))[0]
    d = lifted - start
    assert np.linalg.norm(d[k]) > 0.01  # the clavicle carried the GH centre, so the test can fail
    at_rest = np.broadcast_to(start, (len(times), *start.shape))
    moved = np.broadcast_to(lifted, at_rest.shape)
    assert np.allclose(trajectories.targets_at(shoulder, times, at_rest), fixed(times), atol=1e-12)
    assert np.allclose(shoulder(times), fixed(times), atol=1e-12)
    assert np.allclose(trajectories.targets_at(shoulder, times, moved)[:, k] - fixed(times)[:, k], d[k], atol=1e-12)
    assert np.allclose(trajectories.targets_at(fixed, times, moved), fixed(times))  # the fixed one stays
    others = [i for i in range(len(skeleton.sides)) if i != k]  # a held side does not follow its shoulder
    assert np.allclose(trajectories.targets_at(shoulder, times, moved)[:, others], fixed(times)[:, others])
    reach = trajectories.targets_at(shoulder, times, moved)[:, k] - lifted[k]
    assert np.allclose(np.linalg.norm(reach, axis=-1), skeleton.arm_length(data, side))
    down = -skeleton.thorax_rotation(data)[:, 1]
    assert [angle_from_down_deg(r, down) for r in reach] == pytest.approx([60.0, 120.0])
    with pytest.raises(ValueError, match="ROM protocol"):
        build(protocol="elsewhere")


def test_planner_cost_reads_the_gh_centre_of_each_rollout(models: dict[str, Path]) -> None:
    """The rollouts' GH-centre sensor is the joint's anchor, and the planner scores a tip against the target where
    that rollout's shoulder put it: tips at the shoulder-relative targets of a lifted shoulder cost nothing with
    shoulder-relative targets and the GH centre's shift with fixed ones (zero controls: no effort term)."""
    model, report, skeleton, side, _, qpos = _sc_elevated(models["default"])
    data = reference_data(model, report.reference_key)
    mujoco.mj_kinematics(model, data)
    build = partial(experiments.stepped_targets, skeleton, data, side=side, direction="flexion", angles=(90.0,),
                    hold_s=1.0)
    lifted = mujoco.MjData(model)
    lifted.qpos[:] = qpos[-1]
    mujoco.mj_forward(model, lifted)
    costs = {}
    for protocol in ("fixed", "shoulder"):
        planner = Planner(model, skeleton, PlannerConfig(nthread=1), build(protocol=protocol))
        try:
            centres = lifted.sensordata[planner.centre_adr].reshape(-1, 3)
            assert np.allclose(centres, [skeleton.shoulder(lifted, s) for s in skeleton.sides])
            times = np.arange(1, planner.nstep + 1) * planner.dt
            tips = trajectories.targets_at(build(protocol="shoulder"), times,
                                           np.broadcast_to(centres, (planner.nstep, *centres.shape)))
            sensors = np.broadcast_to(lifted.sensordata, (1, planner.nstep, model.nsensordata)).copy()
            sensors[:, :, planner.tip_adr] = tips.reshape(1, planner.nstep, -1)
            costs[protocol] = float(planner.costs(np.zeros((1, planner.nstep, model.nu)), sensors, 0.0).sum())
        finally:
            planner.close()
    shift = np.linalg.norm(skeleton.shoulder(lifted, side) - skeleton.shoulder(data, side))
    assert shift > 0.01
    assert costs["shoulder"] == pytest.approx(0.0, abs=1e-9)
    assert costs["fixed"] == pytest.approx(PlannerConfig().w_position * shift, rel=1e-6)
