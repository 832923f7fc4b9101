"""Muscle operating lengths: the report's normalized lengths against MuJoCo's, the `fibre_length` rule
(specs/shoulder-fibre-lengths.yaml) in the compiled model, the ROM probes' muscle record, and the
passive curves of tools/passive_muscle_lengths.py."""

from __future__ import annotations

import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from shoulder_runtime.anatomy.frames import axis_in_thorax
from shoulder_runtime.anatomy.rom import _crossing_muscles
from shoulder_runtime.model.muscles import normalized_lengths
from shoulder_runtime.model.index import ModelIndex, reference_key
from shoulder_runtime.model.report import report_beside
from shoulder_runtime.model.subject import load_subject
from shoulder_runtime.validate.length_range import check_length_ranges
from builds import COMPILER, ROOT, built, tool

FIBRE_SPEC = ROOT / "specs" / "shoulder-fibre-lengths.yaml"


@pytest.fixture(scope="module")
def fibre_model(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """specs/shoulder-fibre-lengths.yaml built (default variant) by the release compiler."""
    import subprocess

    if not COMPILER.is_file():
        pytest.skip(f"{COMPILER} not built: run `make build` (make test builds it first)")
    out = tmp_path_factory.mktemp("fibre")
    subprocess.run([str(COMPILER), str(FIBRE_SPEC), "--out", str(out), "--quiet"], check=True,
                   capture_output=True, text=True)
    return out / "shoulder-fibre-lengths.xml"


def reference_state(path: Path) -> tuple[mujoco.MjModel, mujoco.MjData, dict]:
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, reference_key(model, report_beside(path).reference_key))
    mujoco.mj_forward(model, data)
    return model, data, json.loads(path.with_suffix(".report.json").read_text())


@pytest.mark.parametrize("which", ["default", "fibre"])
def test_report_normalized_lengths_are_mujocos(which: str, fibre_model: Path) -> None:
    """The compiler's reference_normalized_length, optimal_length_m and normalized_length_span are MuJoCo's
    L0 and L (mju_muscleGain's normalization) of the compiled model, muscle by muscle."""
    path = built("shoulder.xml") if which == "default" else fibre_model
    model, data, raw = reference_state(path)
    index = ModelIndex.of(model)
    for row in raw["muscles"]:
        a = index.muscles[row["name"]]
        lo, hi = model.actuator_lengthrange[a]
        r0, r1 = model.actuator_gainprm[a, :2]
        assert row["optimal_length_m"] == pytest.approx((hi - lo) / (r1 - r0), rel=1e-12), row["name"]
        assert row["reference_normalized_length"] == pytest.approx(
            normalized_lengths(model, data, np.array([a]))[0], abs=1e-9), row["name"]
        span = [r0 + (length - lo) * (r1 - r0) / (hi - lo) for length in row["length_span_m"]]
        assert row["normalized_length_span"] == pytest.approx(span, abs=1e-9), row["name"]
        if row["length_range_rule"] == "joint_ranges":
            assert row["length_span_m"] == row["length_range_m"]
            assert row["normalized_length_span"] == pytest.approx([r0, r1], abs=1e-12)


def test_fibre_spec_reference_lengths_are_the_cited_ones(fibre_model: Path) -> None:
    """In MuJoCo itself, each cited muscle's L at the reference is its reference_normalized and one
    optimal fibre length of extra path adds 1 to L; platysma (no peer) keeps the joint-range rule."""
    model, data, raw = reference_state(fibre_model)
    index = ModelIndex.of(model)
    rules = {row["name"]: row["length_range_rule"] for row in raw["muscles"]}
    assert {n for n, rule in rules.items() if rule == "joint_ranges"} == {"platysma_r", "platysma_l"}
    for row in raw["muscles"]:
        cited = row["fibre_length"]
        if cited is None:
            continue
        a = index.muscles[row["name"]]
        ell = normalized_lengths(model, data, np.array([a]))[0]
        assert ell == pytest.approx(cited["reference_normalized"], abs=1e-9), row["name"]
        stretched = mujoco.MjData(model)
        stretched.actuator_length[a] = data.actuator_length[a] + cited["optimal_m"]
        assert normalized_lengths(model, stretched, np.array([a]))[0] == pytest.approx(ell + 1.0, abs=1e-9)


def test_length_range_check_holds_the_fibre_rule(fibre_model: Path, tmp_path: Path) -> None:
    """shoulder-validate's length-range check passes the fibre build (its span still bounds the sampled
    paths) and fails it once one cited number disagrees with the compiled lengthrange."""
    outcome = check_length_ranges(load_subject(fibre_model))
    assert outcome.passed, outcome.message
    # every right muscle the spec gives a fibre_length, mirrored onto the left side
    cited = FIBRE_SPEC.read_text().count("      fibre_length:\n")
    assert cited > 0 and outcome.numbers["fibre_length_muscles"] == 2 * cited
    raw = json.loads(fibre_model.with_suffix(".report.json").read_text())
    row = next(r for r in raw["muscles"] if r["name"] == "deltoid_clavicular_r")
    row["fibre_length"]["reference_normalized"] += 0.01
    report = tmp_path / "tampered.report.json"
    report.write_text(json.dumps(raw))
    outcome = check_length_ranges(load_subject(fibre_model, report))
    assert not outcome.passed and "fibre-length rule not met" in outcome.message and "deltoid_clavicular_r" in outcome.message


def test_probe_record_lists_crossing_muscles_with_mujocos_passive_force(fibre_model: Path) -> None:
    """The ROM probe's muscle record: only muscles with a moment about the probed joint, their L as
    MuJoCo normalizes it and their tension equal to MuJoCo's passive force (activation 0)."""
    model, data, _ = reference_state(fibre_model)
    report = report_beside(fibre_model)
    joint = model.joint(report.side("r").joints["glenohumeral"])
    parent = model.body_parentid[joint.bodyid[0]]
    # 60 deg of GH extension (thorax axis in the parent frame): stretches the flexors
    thorax = data.xmat[model.body(report.root_bone).id].reshape(3, 3)
    axis = data.xmat[parent].reshape(3, 3).T @ thorax @ axis_in_thorax("flexion_extension", 1.0)
    quat = np.zeros(4)
    mujoco.mju_axisAngle2Quat(quat, axis, math.radians(-60.0))
    data.qpos[joint.qposadr[0]: joint.qposadr[0] + 4] = quat
    data.act[:] = 0.0
    mujoco.mj_forward(model, data)
    index = ModelIndex.of(model)
    record = _crossing_muscles(model, data, index, range(joint.dofadr[0], joint.dofadr[0] + 3))
    assert "deltoid_clavicular_r" in record and "trapezius_descending_r" not in record
    assert not any(name.endswith("_l") for name in record)
    assert any(v["norm_length"] > 1.0 for v in record.values()), "some GH muscle is stretched at 60 deg"
    forces = [v["force_n"] for v in record.values()]
    assert forces == sorted(forces, reverse=True)
    for name, v in record.items():
        a = index.muscles[name]
        bias = mujoco.mju_muscleBias(data.actuator_length[a], model.actuator_lengthrange[a],
                                     model.actuator_acc0[a], model.actuator_gainprm[a, :9])
        assert v["force_n"] == pytest.approx(-bias, abs=1e-9), name
        assert v["norm_length"] == pytest.approx(normalized_lengths(model, data, np.array([a]))[0], abs=1e-12)


# ----------------------------------------------------------------------------- tools/passive_muscle_lengths.py

MOBL_CURVE = {"e0": 0.0, "e1": 0.6405, "k_low": 0.0751, "k_iso": 6.3163, "curviness": 0.6658}


@pytest.mark.parametrize("curve", [MOBL_CURVE, tool("passive_muscle_lengths").passive_curve(None)])
def test_millard_passive_curve_meets_its_defining_points(curve: dict) -> None:
    """Zero at 1 + e0, one at 1 + e1 with slope k_iso, rising and smooth in between (OpenSim's definition)."""
    pm = tool("passive_muscle_lengths")
    f = lambda ell: pm.millard_passive(ell, curve)  # noqa: E731
    x_zero, x_iso = 1 + curve["e0"], 1 + curve["e1"]
    assert f(x_zero) == pytest.approx(0.0, abs=1e-12) and f(0.9) == 0.0
    assert f(x_iso) == pytest.approx(1.0, abs=1e-9)
    h = 1e-6
    assert (f(x_iso) - f(x_iso - h)) / h == pytest.approx(curve["k_iso"], rel=1e-3)
    ells = np.linspace(x_zero, x_iso, 400)
    values = np.array([f(e) for e in ells])
    assert np.all(np.diff(values) > 0)
    assert np.max(np.abs(np.diff(values, 2))) < 1e-3  # no kink at the two segments' joint


def test_mujoco_passive_curve_is_the_engines() -> None:
    pm = tool("passive_muscle_lengths")
    prm = np.array([0.75, 1.05, 1.0, 200.0, 0.5, 1.6, 1.5, 1.3, 1.2])
    lengthrange = np.array([0.1, 0.13])  # L0 = 0.1 m
    for ell in (0.9, 1.1, 1.3, 1.45, 1.8):
        length = lengthrange[0] + (ell - prm[0]) * 0.1
        assert pm.mujoco_passive(ell, 1.3, 1.6) == pytest.approx(-mujoco.mju_muscleBias(length, lengthrange, 1.0, prm))


def test_normalized_fibre_length_with_and_without_pennation() -> None:
    pm = tool("passive_muscle_lengths")
    assert pm.normalized(0.25, {"l_opt": 0.1, "l_s": 0.13, "alpha0": 0.0}) == pytest.approx(1.2)
    # constant thickness: at optimal length the fibre's projection is l_opt cos(alpha0)
    alpha = 0.3
    assert pm.normalized(0.13 + 0.1 * math.cos(alpha), {"l_opt": 0.1, "l_s": 0.13, "alpha0": alpha}) == pytest.approx(1.0)
