"""Export of simulated motion: ISB angles, OpenSim storage files, CSV and keyframes, read back."""

from __future__ import annotations

import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from shoulder_runtime.anatomy.frames import axis_in_thorax
from shoulder_runtime.anatomy.isb import MIRROR, coordinate_names, isb_angles, xzy_angles, yxy_angles, yxz_angles
from shoulder_runtime.control import cli as mpc
from shoulder_runtime.experiments import cli as experiments
from shoulder_runtime.export import export_motion
from shoulder_runtime.export.keyframes import read_keyframes, read_qpos, write_keyframes
from shoulder_runtime.export.motion import Motion, motion_tables, tendon_force
from shoulder_runtime.export.storage import read_csv, read_storage
from shoulder_runtime.model.index import reference_data
from shoulder_runtime.model.report import Report, report_beside
from shoulder_runtime.model.rotations import axis_angle_quats
from standin import write_standin

LATERAL = {"r": 1.0, "l": -1.0}  # the lateral sign of each side of the default spec


def rotation(axis: np.ndarray, degrees: float) -> np.ndarray:
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, axis_angle_quats(axis, math.radians(degrees)))
    return matrix.reshape(3, 3)


X, Y, Z = np.eye(3)


def test_sequences_recover_the_angles_they_were_composed_from() -> None:
    rng = np.random.default_rng(1)
    for a, b, c in rng.uniform(-80, 80, (50, 3)):
        got = yxz_angles(rotation(Y, a) @ rotation(X, b) @ rotation(Z, c))
        assert np.allclose(np.degrees(got), (a, b, c), atol=1e-9)
        got = yxy_angles(rotation(Y, a) @ rotation(X, -abs(b)) @ rotation(Y, c))
        assert np.allclose(np.degrees(got), (a, -abs(b), c), atol=1e-9)
        got = xzy_angles(rotation(X, a) @ rotation(Z, b) @ rotation(Y, c))
        assert np.allclose(np.degrees(got), (a, b, c), atol=1e-9)
    # X-Z'-Y'' at its lock (Z' = +-90): X and Y'' coincide, the turn goes to the first angle
    assert np.allclose(np.degrees(xzy_angles(rotation(X, 20) @ rotation(Z, 90) @ rotation(Y, 5))), (15, 90, 0),
                       atol=1e-6)
    # Arm hanging: no plane of elevation, the whole turn is axial rotation.
    assert np.allclose(np.degrees(yxy_angles(rotation(Y, 25))), (0, 0, 25), atol=1e-9)


@pytest.mark.parametrize("side", ["r", "l"])
def test_named_angles_follow_the_anatomical_motions(side: str) -> None:
    """Rotations about the anatomy analyses' axes (anatomy_frames) read as the motions they name."""
    lateral = LATERAL[side]
    abduction, flexion = axis_in_thorax("abduction_adduction", lateral), axis_in_thorax("flexion_extension", lateral)
    axial = axis_in_thorax("axial_rotation", lateral)
    angles = isb_angles({"humerus": rotation(abduction, 40)}, side, lateral)
    assert angles[f"th_elevation_{side}"] == pytest.approx(40)
    assert angles[f"th_plane_of_elevation_{side}"] == pytest.approx(0, abs=1e-9)
    angles = isb_angles({"humerus": rotation(flexion, 70) @ rotation(axial, 20)}, side, lateral)
    assert angles[f"th_plane_of_elevation_{side}"] == pytest.approx(90)
    assert angles[f"th_elevation_{side}"] == pytest.approx(70)
    # ISB's Y-X-Y: a pure forward flexion reads axial rotation -90 (minus the plane of elevation).
    assert angles[f"th_axial_rotation_{side}"] == pytest.approx(20 - 90)
    scapula = rotation(abduction, 12)
    clavicle = rotation(axial, 8) @ rotation(abduction, 15)
    angles = isb_angles({"clavicle": clavicle, "scapula": scapula, "humerus": scapula @ rotation(abduction, 30)}, side,
                        lateral)
    assert angles[f"sc_elevation_{side}"] == pytest.approx(15)
    assert angles[f"sc_protraction_{side}"] == pytest.approx(8)
    assert angles[f"st_upward_rotation_{side}"] == pytest.approx(12)
    assert angles[f"gh_elevation_{side}"] == pytest.approx(30)
    assert angles[f"th_elevation_{side}"] == pytest.approx(42)
    assert list(angles) == coordinate_names(side)
    # X-Z'-Y'' reads the humerus's turn about its own axis on the scapula whatever its elevation, + internal
    twisted = isb_angles({"scapula": scapula, "humerus": scapula @ rotation(abduction, 30) @ rotation(axial, -25)},
                         side, lateral)
    assert twisted[f"gh_xzy_axial_rotation_{side}"] == pytest.approx(-25)


def test_left_angles_are_the_right_ones_of_the_mirror_image() -> None:
    rng = np.random.default_rng(2)
    right = {bone: rotation(rng.normal(size=3), rng.uniform(5, 60)) for bone in ("clavicle", "scapula", "humerus")}
    left = {bone: MIRROR @ r @ MIRROR for bone, r in right.items()}
    r, l = isb_angles(right, "r", 1.0), isb_angles(left, "l", -1.0)
    assert np.allclose([r[n] for n in coordinate_names("r")], [l[n] for n in coordinate_names("l")])


@pytest.fixture(scope="module")
def model_path(models: dict[str, Path]) -> Path:
    """The compiled default model when built, else the stand-in."""
    return models["default"]


@pytest.fixture(scope="module")
def recorded(model_path: Path) -> tuple[mujoco.MjModel, Report, Motion, np.ndarray]:
    """0.2 s from the reference pose under random muscle controls, recorded as the plant loop does."""
    model = mujoco.MjModel.from_xml_path(str(model_path))
    report = report_beside(model_path)
    data = reference_data(model, report.reference_key)
    initial_act = data.act.copy()
    rng = np.random.default_rng(0)
    rows: dict[str, list[np.ndarray]] = {k: [] for k in ("times", "qpos", "ctrl", "force", "act")}
    for step in range(100):
        if step % 25 == 0:
            data.ctrl[:] = rng.uniform(0, 1, model.nu)
        rows["times"].append(np.array(data.time))
        rows["qpos"].append(data.qpos.copy())
        rows["act"].append(data.act.copy())
        mujoco.mj_step(model, data)
        rows["ctrl"].append(data.ctrl.copy())
        rows["force"].append(data.actuator_force.copy())
    a = {k: np.array(v) for k, v in rows.items()}
    return model, report, Motion(a["times"], a["qpos"], a["ctrl"], a["force"], initial_act), a["act"]


def test_exported_files_read_back(recorded: tuple[mujoco.MjModel, Report, Motion, np.ndarray], tmp_path: Path) -> None:
    model, report, motion, act = recorded
    paths = export_motion(model, report, motion, tmp_path, stem="raise", keyframe_every_s=0.05)
    tables = motion_tables(model, report, motion, "raise")
    assert {p.name for p in paths} == ({f"raise_{k}.csv" for k in tables} | {"raise_coordinates.mot"}
                                       | {f"raise_{k}.sto" for k in tables if k != "coordinates"}
                                       | {"raise_keyframes.xml"})
    head = (tmp_path / "raise_coordinates.mot").read_text().splitlines()
    assert head[:6] == ["raise coordinates", "version=1", f"nRows={len(motion.times)}",
                        f"nColumns={len(tables['coordinates'].columns) + 1}", "inDegrees=yes", "endheader"]
    assert head[6].split("\t")[0] == "time" and "gh_elevation_r" in head[6].split("\t")
    for key, table in tables.items():
        suffix = ".mot" if key == "coordinates" else ".sto"
        for back in (read_storage(tmp_path / f"raise_{key}{suffix}"), read_csv(tmp_path / f"raise_{key}.csv")):
            assert back.columns == table.columns
            assert np.allclose(back.times, motion.times)
            assert np.allclose(back.values, table.values, rtol=1e-8, atol=1e-12)
        assert read_storage(tmp_path / f"raise_{key}{suffix}").in_degrees == (key == "coordinates")
    # Activations are the simulator's own, not an approximation of them.
    muscles = [model.actuator(name).id for name in tables["activations"].columns]
    assert np.allclose(tables["activations"].values, act[:, model.actuator_actadr[muscles]], atol=1e-12)
    assert np.all(tables["muscle_forces"].values >= 0)
    # Keyframes: every 0.05 s plus the last pose, each the recorded qpos.
    keys = read_keyframes(tmp_path / "raise_keyframes.xml")
    assert list(keys)[0] == "t0.000" and len(keys) == 5
    last = read_qpos(tmp_path / "raise_keyframes.xml", None, model.nq)
    assert np.allclose(last, motion.qpos[-1])


def test_ligament_force_is_the_force_mujoco_applies(
        recorded: tuple[mujoco.MjModel, Report, Motion, np.ndarray]) -> None:
    """Summed through the tendon Jacobians, the tendon forces give MuJoCo's passive generalised force."""
    model, _, motion, _ = recorded
    data = mujoco.MjData(model)
    rng = np.random.default_rng(3)
    data.qpos[:] = motion.qpos[-1]
    data.qvel[:] = rng.normal(0, 2, model.nv)
    mujoco.mj_forward(model, data)
    tendons = np.arange(model.ntendon)
    pulling = tendon_force(model, data, tendons)
    assert np.any(pulling > 1.0)
    jacobian = np.zeros((model.ntendon, model.nv))
    if data.ten_J.size == jacobian.size:
        jacobian[:] = data.ten_J.reshape(jacobian.shape)
    else:  # stored sparse
        mujoco.mju_sparse2dense(jacobian, data.ten_J, model.ten_J_rownnz, model.ten_J_rowadr, model.ten_J_colind)
    expected = data.qfrc_spring + data.qfrc_damper + model.dof_damping * data.qvel
    assert np.allclose(-jacobian.T @ pulling, expected, atol=1e-8 * max(1.0, np.abs(expected).max()))


def test_ligaments_only_pull_whatever_the_joints_speed(
        recorded: tuple[mujoco.MjModel, Report, Motion, np.ndarray]) -> None:
    """A slack ligament carries no force, moving or not (MuJoCo's tendon damping would break this)."""
    model, report, motion, _ = recorded
    ligaments = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, lig.name) for lig in report.ligaments]
    data = mujoco.MjData(model)
    rng = np.random.default_rng(5)
    for qpos in motion.qpos[:: max(1, len(motion.qpos) // 5)]:
        data.qpos[:] = qpos
        data.qvel[:] = rng.normal(0, 5, model.nv)
        mujoco.mj_forward(model, data)
        forces = tendon_force(model, data, np.array(ligaments))
        slack = data.ten_length[ligaments] <= model.tendon_lengthspring[ligaments, 1]
        assert np.all(forces >= 0.0)
        assert np.all(forces[slack] == 0.0)


def test_mpc_cli_exports_a_run_and_prints_no_nan(model_path: Path, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture) -> None:
    summary = tmp_path / "mpc.json"
    code = mpc.main([str(model_path), "--seconds", "0.1", "--samples", "8", "--json", str(summary),
                     "--export", str(tmp_path / "motion")])
    assert code == 0
    printed = capsys.readouterr()
    assert "nan" not in (printed.out + printed.err).lower()
    assert json.loads(summary.read_text())["sides"]["r"]["rms_error_m"] is None  # too short for an RMS after 0.3 s
    coordinates = read_storage(tmp_path / "motion" / "static_coordinates.mot")
    assert coordinates.in_degrees and "gh_elevation_r" in coordinates.columns
    assert len(coordinates.times) == 50 and np.all(np.isfinite(coordinates.values))
    forces = read_storage(tmp_path / "motion" / "static_ligament_forces.sto")
    assert not forces.in_degrees and len(forces.times) == 50


def test_experiments_cli_exports_every_run(model_path: Path, tmp_path: Path) -> None:
    folder = model_path.parent
    stem = model_path.stem
    assert experiments.main(["--smoke", "--models", str(folder), "--stem", stem, "--out", str(tmp_path),
                             "--only", "tracking", "--export"]) == 0
    runs = sorted(p.name for p in (tmp_path / "export").iterdir())
    assert runs == ["tracking_semicircle", "tracking_static"]
    raised = read_storage(tmp_path / "export" / "tracking_semicircle" / "tracking_semicircle_coordinates.mot")
    assert raised.times[-1] == pytest.approx(1.5, abs=0.01)
    assert np.all(np.isfinite(raised.values))


def test_keyframe_file_is_an_mjcf_fragment_the_model_can_include(tmp_path: Path) -> None:
    path = write_standin(tmp_path)["default"]
    model = mujoco.MjModel.from_xml_path(str(path))
    poses = np.stack([model.key_qpos[0], model.key_qpos[0]])
    poses[1, :4] = axis_angle_quats(Y, 0.3)
    write_keyframes(tmp_path / "keys.xml", np.array([0.0, 0.5]), poses, None, every_s=0.5)
    text = path.read_text().replace("</mujoco>", '<include file="keys.xml"/>\n</mujoco>')
    (tmp_path / "with_keys.xml").write_text(text)
    included = mujoco.MjModel.from_xml_path(str(tmp_path / "with_keys.xml"))
    assert included.nkey == model.nkey + 2
    assert included.key("t0.500").time[0] == pytest.approx(0.5)
    assert np.allclose(included.key("t0.500").qpos, poses[1])
