"""shoulder-anatomy: passive ROM and moment arms.

The tests on out/shoulder*.xml skip when it is not built (`make test`
builds it first); the fixture-model tests always run.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from shoulder_runtime.anatomy import cli as anatomy
from shoulder_runtime.anatomy import rom_verdicts
from shoulder_runtime.anatomy.frames import AXES, axis_in_thorax, motion_name
from shoulder_runtime.anatomy.moment_arms import GRID_DEG, MA_AXES, Sweep, all_sweeps, anatomical_muscles, sweep
from shoulder_runtime.anatomy.references import ROM_REFERENCES
from shoulder_runtime.anatomy.report import contact_sentence
from shoulder_runtime.anatomy.rom import (
    PROBE_DEFAULTS,
    ProbeSettings,
    abducted_rotation,
    abducted_rotation_axis,
    locked_model,
    passive_rom,
    probed_joints,
    run_probe,
)
from shoulder_runtime.model.index import ModelIndex, reference_data
from shoulder_runtime.model.report import report_beside
from shoulder_runtime.model.rotations import rotation_vector
from builds import built, tool

# The default spec's right-side joints, one per role.
DEFAULT_JOINTS = ("glenohumeral_r", "sternoclavicular_r", "acromioclavicular_r")
# Shorter than the CLI's 10 s: the GH probes settle within ~3 s or pass 170 deg within ~2 s.
FAST = ProbeSettings(max_s=6.0)


def locked(path: Path, joint: str, axis: np.ndarray | None = None) -> mujoco.MjModel:
    return locked_model(path, report_beside(path), joint, axis)


def ligaments_alone(model: mujoco.MjModel) -> mujoco.MjModel:
    """The model with bone contact switched off, so that only ligaments (and muscles) can stop a probe."""
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    return model


# ----------------------------------------------------------------------------- frames


def test_axes_mirror_so_positive_is_the_same_motion_on_both_sides() -> None:
    right = {a: axis_in_thorax(a, 1.0) for a in ("abduction_adduction", "flexion_extension", "axial_rotation")}
    left = {a: axis_in_thorax(a, -1.0) for a in right}
    # Abducting the right arm (hanging along -y) moves it to +z (right); the left one to -z.
    arm = np.array([0.0, -1.0, 0.0])
    small = 0.1
    for side, axes, lateral in (("r", right, 1.0), ("l", left, -1.0)):
        rotated = arm + small * np.cross(axes["abduction_adduction"], arm)
        assert np.sign(rotated[2]) == lateral, side
        forward = arm + small * np.cross(axes["flexion_extension"], arm)
        assert forward[0] > 0, side  # flexion moves the arm anteriorly (+x)
    assert motion_name("glenohumeral", "abduction_adduction", "positive") == "abduction"
    assert motion_name("sternoclavicular", "axial_rotation", "negative") == "retraction"


def test_rotation_vector_of_an_axis_angle_rotation() -> None:
    quat = np.zeros(4)
    mujoco.mju_axisAngle2Quat(quat, np.array([0.0, 0.6, 0.8]), 2.5)
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, quat)
    assert np.allclose(rotation_vector(mat.reshape(3, 3)), 2.5 * np.array([0.0, 0.6, 0.8]))


# ----------------------------------------------------------------------------- fixture model


def test_fixture_finite_differences_equal_actuator_moment(fixture_models: dict[str, Path]) -> None:
    model = mujoco.MjModel.from_xml_path(str(fixture_models["default"]))
    report = report_beside(fixture_models["default"])
    for axis in MA_AXES:
        s = sweep(model, report, "r", axis, np.arange(0.0, 121.0, 10.0))
        assert s.max_disagreement_m < 1e-7, axis
        assert np.abs(s.fd).max() > 1e-3  # the fixture's muscles do cross the joint


def test_fixture_gh_rom_bounded_only_with_its_ligament(fixture_models: dict[str, Path]) -> None:
    """The fixture's one ligament stops abduction (about -x) at 0.2 N m; without it the arm keeps going."""
    settings = ProbeSettings(torque_nm=0.2, max_s=6.0)
    axis = axis_in_thorax("abduction_adduction", 1.0)
    results = {}
    for variant in ("default", "no-ligaments"):
        model = locked(fixture_models[variant], "glenohumeral_r", axis)
        results[variant] = run_probe(model, "glenohumeral_r", axis, 1.0, settings, "ligaments_only")
    assert results["default"].bounded, results["default"]
    assert list(results["default"].taut) == ["glenohumeral_r"]
    assert not results["no-ligaments"].bounded, results["no-ligaments"]
    assert results["no-ligaments"].angle_deg > 3 * results["default"].angle_deg


# ----------------------------------------------------------------------------- real model


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(built("shoulder.xml")))


@pytest.fixture(scope="module")
def right_sweeps(model: mujoco.MjModel) -> dict[str, Sweep]:
    return {s.axis: s for s in all_sweeps(model, report_beside(built("shoulder.xml")), "gh", ["r"])}


@pytest.mark.parametrize("condition", ["passive_muscle", "ligaments_only"])
def test_gh_rom_bounded_with_ligaments_and_unbounded_without(condition: str) -> None:
    """Guided GH abduction and adduction, bone contact off: finite with ligaments, past 170 deg without."""
    axis = axis_in_thorax("abduction_adduction", 1.0)
    with_lig = ligaments_alone(locked(built("shoulder.xml"), "glenohumeral_r", axis))
    without = ligaments_alone(locked(built("shoulder-no-ligaments.xml"), "glenohumeral_r", axis))
    for sign in (1.0, -1.0):
        bounded = run_probe(with_lig, "glenohumeral_r", axis, sign, FAST, condition)
        assert bounded.status == "bounded", (sign, bounded)
        assert 0 < bounded.angle_deg < FAST.limit_deg
        assert bounded.taut, "a bounded GH motion must be held by a taut ligament"
        assert bounded.ligament_torque_nm == pytest.approx(FAST.torque_nm, rel=0.05)
        free = run_probe(without, "glenohumeral_r", axis, sign, FAST, condition)
        assert free.status == "unbounded", (sign, free)
        assert free.total_deg > FAST.limit_deg


@pytest.mark.parametrize("joint", DEFAULT_JOINTS)
def test_every_joint_bounded_in_all_six_directions_by_ligaments_only(joint: str) -> None:
    """Ligaments alone (actuators and bone contact off) stop each guided probe of GH, SC and AC; without
    them none stops."""
    for axis_name in AXES:
        axis = axis_in_thorax(axis_name, 1.0)
        with_lig = ligaments_alone(locked(built("shoulder.xml"), joint, axis))
        without = ligaments_alone(locked(built("shoulder-no-ligaments.xml"), joint, axis))
        for sign in (1.0, -1.0):
            held = run_probe(with_lig, joint, axis, sign, FAST, "ligaments_only")
            assert held.status == "bounded", (axis_name, sign, held)
            assert held.taut and held.ligament_torque_nm == pytest.approx(FAST.torque_nm, rel=0.05)
            free = run_probe(without, joint, axis, sign, FAST, "ligaments_only")
            assert free.status == "unbounded", (axis_name, sign, free)


def test_calibrated_slack_lengths_in_the_spec_are_current() -> None:
    """The spec's calibrated slack lengths equal what tools/calibrate_ligament_slack.py gives now,
    so moving a band's points without rerunning the tool fails here."""
    calibrate = tool("calibrate_ligament_slack")
    model = built("shoulder.xml")
    in_spec = {row["name"]: row["slack_length_m"]
               for row in json.loads(model.with_suffix(".report.json").read_text())["ligaments"]}
    for band, (slack, why) in calibrate.calibrate(str(model)).items():
        assert in_spec[band] == pytest.approx(slack, abs=1e-5), (band, why)


def test_clock_placed_capsule_sites_in_the_spec_are_current() -> None:
    """The capsule sites placed at a published clock position on the glenoid rim equal what
    tools/place_capsule_sites.py gives now, and every capsule band's scapular end lies on the side of the glenoid
    its name says (anterior 1-5 o'clock, posterior 7-11). The tool's anatomical-neck rule for humeral ends puts
    the MGHL's (MoBL's m_glenohum-P1, digitised independently) within the capsule's narrowest humeral footprint
    along the subscapularis insertion, 5.1 mm (J Exp Orthop 2018, doi:10.1186/s40634-018-0134-8, Table 2)."""
    place = tool("place_capsule_sites")
    path = built("shoulder.xml")
    model = mujoco.MjModel.from_xml_path(str(path))
    sites, hours, necks = place.measure(str(path))
    assert sites
    for name, pos in sites.items():
        assert model.site(name).pos == pytest.approx(pos, abs=1e-6), name
    for band in ("glenohumeral_middle_r", "glenohumeral_inferior_r"):
        assert 1.0 <= hours[band][0] <= 5.0, (band, hours[band])
    for band in ("glenohumeral_posterior_r", "glenohumeral_posterosuperior_r"):
        assert 7.0 <= hours[band][0] <= 11.0, (band, hours[band])
    assert necks["glenohumeral_middle_r"][1] < 0.0051, necks["glenohumeral_middle_r"]


def test_chest_wall_stops_gh_adduction_without_ligaments() -> None:
    """The humeral shaft capsule meets the rib hull: adduction stops at the chest wall, ligaments or not, about
    where the reference pose's gap between them closes (the gap over its distance from the GH centre)."""
    path = built("shoulder-no-ligaments.xml")
    report = report_beside(path)
    raw = mujoco.MjModel.from_xml_path(str(path))
    data = reference_data(raw, report.reference_key)
    fromto = np.zeros(6)
    gap = mujoco.mj_geomDistance(raw, data, raw.geom("humerus_shaft_r").id, raw.geom("rib_hull").id, 1.0, fromto)
    lever = np.linalg.norm(fromto[:3] - data.xpos[raw.body(report.sides[0].bone("humerus")).id])
    closes_deg = np.degrees(np.arctan2(gap, lever))
    axis = axis_in_thorax("abduction_adduction", 1.0)
    without = locked(path, "glenohumeral_r", axis)
    result = run_probe(without, "glenohumeral_r", axis, -1.0, FAST, "ligaments_only")
    assert result.bounded and not result.taut, result
    assert 0.5 * closes_deg < abs(result.angle_deg) < 1.5 * closes_deg, (result, closes_deg)


def test_free_ball_gh_adduction_without_ligaments_keeps_growing() -> None:
    without = ligaments_alone(locked(built("shoulder-no-ligaments.xml"), "glenohumeral_r"))
    axis = axis_in_thorax("abduction_adduction", 1.0)
    result = run_probe(without, "glenohumeral_r", axis, -1.0, FAST, "passive_muscle")
    assert result.status == "unbounded"


def test_locked_model_holds_the_other_joints_at_reference() -> None:
    path = built("shoulder.xml")
    full = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(full)
    mujoco.mj_resetDataKeyframe(full, data, 0)
    mujoco.mj_forward(full, data)
    single = locked(path, "glenohumeral_r")
    ldata = mujoco.MjData(single)
    mujoco.mj_forward(single, ldata)
    assert single.njnt == 1 and single.opt.gravity.tolist() == [0.0, 0.0, 0.0]
    assert np.allclose(ldata.ten_length, data.ten_length, atol=1e-12)
    for body in ("clavicle_r", "scapula_r", "humerus_l"):
        assert np.allclose(ldata.xpos[single.body(body).id], data.xpos[full.body(body).id], atol=1e-12)


def test_moment_arm_finite_differences_equal_actuator_moment(right_sweeps: dict[str, Sweep]) -> None:
    for axis, s in right_sweeps.items():
        assert s.max_disagreement_m < 1e-6, axis
    # and the rhythm variant, whose GH axis moves with the scapula
    path = built("shoulder.xml")
    rhythm = sweep(mujoco.MjModel.from_xml_path(str(path)), report_beside(path), "r", "abduction", variant="rhythm")
    assert rhythm.max_disagreement_m < 1e-6


def test_a_flip_is_a_jump_and_a_steep_smooth_curve_is_not() -> None:
    angles = np.arange(0.0, 35.0, 5.0)
    steep = 0.004 * np.arange(len(angles))  # 4 mm more per 5 deg step, evenly
    flipped = steep.copy()
    flipped[3] = -0.012  # at 15 deg the path is on the other side of the head
    s = Sweep("r", "flexion", "gh", angles, ["steep", "flipped"], np.column_stack([steep, flipped]), np.zeros((7, 2)))
    assert [(j["muscle"], j["from_deg"]) for j in s.jumps()] == [("flipped", 10.0), ("flipped", 15.0)]


def test_no_gh_moment_arm_jumps_from_rest_to_150_degrees(right_sweeps: dict[str, Sweep]) -> None:
    """Every actuator on its own, over the whole grid: the verdicts judge strand means, and their reference
    data start at 10 deg, so a strand flipping side near rest (a wrap plane through the sphere centre)
    would otherwise pass unnoticed."""
    jumps = [j for s in right_sweeps.values() for j in s.jumps()]
    assert not jumps, jumps


@pytest.mark.parametrize("axis", [
    "abduction",
    pytest.param("flexion", marks=pytest.mark.xfail(strict=True, reason=(
        "deltoid_acromial_anterior_r: its infinite wrap cylinder humeral_head_anterolateral_r switches off "
        "where the origin's projection along its axis enters the radius (+8.4 mm, 95-100 deg humerothoracic)"))),
])
def test_no_rhythm_moment_arm_jumps(model: mujoco.MjModel, axis: str) -> None:
    """The 2:1 rhythm sweep (GH and girdle together, as the MPC moves the arm) has no jumps either."""
    s = sweep(model, report_beside(built("shoulder.xml")), "r", axis, variant="rhythm")
    jumps = s.jumps()
    assert not jumps, jumps


def test_left_side_mirrors_the_right(model: mujoco.MjModel, right_sweeps: dict[str, Sweep]) -> None:
    left = {s.axis: s for s in all_sweeps(model, report_beside(built("shoulder.xml")), "gh", ["l"])}
    for axis in MA_AXES:
        assert [m[:-2] for m in left[axis].muscles] == [m[:-2] for m in right_sweeps[axis].muscles]
        assert np.allclose(left[axis].fd, right_sweeps[axis].fd, atol=1e-6)


def test_deltoid_acromial_abducts_between_30_and_90_degrees(right_sweeps: dict[str, Sweep]) -> None:
    s = right_sweeps["abduction"]
    window = (s.angles_deg >= 30) & (s.angles_deg <= 90)
    strands = anatomical_muscles(report_beside(built("shoulder.xml")), "r")["deltoid_acromial"]
    assert np.all(s.mean_column(strands)[window] > 0)
    for strand in strands:  # each strand abducts too: the split is front and back of one abductor
        assert np.all(s.column(strand)[window] > 0)


def test_scapulothoracic_muscles_have_no_gh_moment_arm(right_sweeps: dict[str, Sweep]) -> None:
    for s in right_sweeps.values():
        for muscle in ("trapezius_descending_r", "serratus_anterior_superior_r", "serratus_anterior_middle_r",
                       "serratus_anterior_inferior_r", "rhomboid_major_r"):
            assert np.abs(s.column(muscle)).max() < 1e-9


def test_cli_writes_tables_csv_figures_and_report(tmp_path: Path, model: mujoco.MjModel) -> None:
    out = tmp_path / "anatomy"
    assert anatomy.main([str(built("shoulder.xml")), "--out", str(out), "--quick"]) == 0
    for name in ("rom.json", "rom.md", "moment_arms.csv", "moment_arms_rhythm.csv", "moment_arms.json",
                 "moment_arms_abduction.png", "moment_arms_flexion.png", "moment_arms_vs_ackland.png", "report.md"):
        assert (out / name).is_file(), name

    with (out / "moment_arms.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert list(rows[0]) == ["muscle", "axis", "angle_deg", "moment_arm_m"]
    muscles = set(ModelIndex.of(model).muscles)
    seen = {(r["muscle"], r["axis"]) for r in rows}
    assert seen == {(m, a) for m in muscles for a in MA_AXES}
    assert len(rows) == len(muscles) * len(MA_AXES) * len(GRID_DEG)

    rom = json.loads((out / "rom.json").read_text())
    table = rom["rom_deg"]
    assert set(table) == {"shoulder", "shoulder-no-ligaments"}
    gh = table["shoulder"]["glenohumeral_r"]["abduction_adduction"]
    assert gh["positive"] is not None and gh["negative"] is not None
    # without ligaments only bone contacts stop the GH: adduction at the chest wall, abduction, flexion and
    # extension where the humeral shaft meets the acromion (no earlier than the ligaments stop them), and
    # axial rotation not at all
    loose = {(axis, d): v for axis, per_axis in table["shoulder-no-ligaments"]["glenohumeral_r"].items()
             for d, v in per_axis.items()}
    held = {(axis, d): v for axis, per_axis in table["shoulder"]["glenohumeral_r"].items()
            for d, v in per_axis.items()}
    assert loose.pop(("abduction_adduction", "negative")) is not None
    for motion in (("abduction_adduction", "positive"), ("flexion_extension", "positive"),
                   ("flexion_extension", "negative")):
        assert loose.pop(motion) >= held[motion] - 0.5, motion
    assert all(v is None for v in loose.values()), loose
    # one pass / fail / context verdict per published range, shown in the report
    assert [(v["joint"], v["motion"]) for v in rom["verdicts"]] == [(r["joint"], r["motion"]) for r in ROM_REFERENCES]
    assert set(rom["abducted"]["runs"]["passive_muscle"]["shoulder"]["glenohumeral_r"]) == {"positive", "negative"}
    report = (out / "report.md").read_text()
    assert report.count("| glenohumeral | extension |") == 1 and "Argued exceptions" in report
    assert "Ackland" in report and "doi:10.1111/j.1469-7580.2008.00965.x" in report
    # one verdict row per GH-crossing muscle and axis, against both references
    verdicts = json.loads((out / "moment_arms.json").read_text())["verdict_table"]
    assert len(verdicts) == 2 + 2 * 11 and all(row.count(" pass") + row.count(" FAIL") == 2 for row in verdicts[2:])
    assert "Verdicts against Ackland 2008 and MoBL-ARMS" in report
    # the contact and probe sentences are the model's and this run's (test_prose.py checks their wording)
    summary = json.loads((out / "summary.json").read_text())
    assert contact_sentence(summary) in report and summary["contact_pairs"] == model.npair
    assert "no sensitivity column (--quick)" in report


# ----------------------------------------------------------------------------- passive ROM vs human ranges


def test_rom_verdict_rules() -> None:
    """Range with tolerance, at-least, contact stop and an unbounded probe, on hand-made runs."""
    run = {"bounded": True, "angle_deg": 94.0, "ligament_torque_nm": 2.0}
    in_range = {"range_deg": [80, 90], "tolerance_deg": 5.0, "compare": "range"}
    assert rom_verdicts.judge(in_range, 94.0, [run], 2.0) == (True, "")
    assert rom_verdicts.judge(in_range, 96.0, [run], 2.0)[0] is False
    assert rom_verdicts.judge(in_range, 74.0, [run], 2.0)[0] is False
    at_least = {"range_deg": [14.6, 14.6], "tolerance_deg": 0.0, "compare": "at_least"}
    assert rom_verdicts.judge(at_least, 40.0, [run], 2.0)[0] is True
    assert rom_verdicts.judge(at_least, 14.0, [run], 2.0)[0] is False
    contact = {"range_deg": [0, 0], "tolerance_deg": 5.0, "compare": "range", "stop": "contact"}
    assert rom_verdicts.judge(contact, 3.0, [run], 2.0)[0] is False  # held by a ligament
    assert rom_verdicts.judge(contact, 3.0, [{**run, "ligament_torque_nm": 0.0}], 2.0)[0] is True
    assert rom_verdicts.judge(in_range, None, [{**run, "bounded": False}], 2.0) == (False, "not bounded")
    assert rom_verdicts.judge({**in_range, "compare": "context"}, 94.0, [run], 2.0)[0] is None


@pytest.fixture(scope="module")
def rom_rows() -> list[dict]:
    """The CLI's ROM comparisons on the default model: guided probes of the first side's GH, SC and AC."""
    path = built("shoulder.xml")
    report = report_beside(path)
    joints = probed_joints(mujoco.MjModel.from_xml_path(str(path)), report, report.sides[0].label)
    rom = passive_rom({"shoulder": path}, joints, PROBE_DEFAULTS, ("guided",), ("passive_muscle",))
    return rom_verdicts.compare(rom, "shoulder", report.sides[0])


def _judged(reference: dict):
    label = rom_verdicts.label(reference)
    argued = rom_verdicts.ARGUED.get((reference["joint"], label))
    marks = [pytest.mark.xfail(strict=True, reason=f"argued exception: {argued}")] if argued else []
    return pytest.param(reference, marks=marks, id=f"{reference['joint']}-{label}-{reference['range_deg']}")


@pytest.mark.parametrize("reference", [_judged(r) for r in ROM_REFERENCES if r["compare"] != "context"])
def test_passive_rom_inside_the_human_range(reference: dict, rom_rows: list[dict]) -> None:
    """Every passive-ROM comparison passes, except the ones argued in rom_verdicts.ARGUED (strict xfail: an
    argued comparison that passes fails here, so that the argument goes)."""
    row = next(r for r in rom_rows if all(r[k] == reference[k] for k in ("joint", "motion", "range_deg", "source")))
    assert row["passed"], f"{row['joint']} {row['label']}: {row['failure']}"


def test_abducted_rotation_probe_starts_from_the_abducted_arm() -> None:
    """At 90 deg of abduction the right humerus points laterally, so internal rotation is about -z (thorax); from
    0 deg the abducted probe is the ordinary rotation probe at the side."""
    path = built("shoulder.xml")
    report = report_beside(path)
    gh = next(j for j in probed_joints(mujoco.MjModel.from_xml_path(str(path)), report, "r") if j.role == "glenohumeral")
    assert np.allclose(abducted_rotation_axis(gh, 90.0), [0.0, 0.0, -1.0], atol=1e-12)
    at_side = abducted_rotation(path, report, gh, FAST, "passive_muscle", abduction_deg=0.0)
    axis = axis_in_thorax("axial_rotation", 1.0)
    guided = locked(path, "glenohumeral_r", axis)
    for direction, sign in (("positive", 1.0), ("negative", -1.0)):
        expected = run_probe(guided, "glenohumeral_r", axis, sign, FAST, "passive_muscle")
        assert at_side[direction]["angle_deg"] == pytest.approx(expected.angle_deg, abs=0.05)


def _ends_inside_wraps(model: mujoco.MjModel, data: mujoco.MjData) -> list[str]:
    """Every path end (site next to a sphere or cylinder wrap) on the wrap's own bone that lies inside the wrap: it
    stays inside in every pose, so the wrap never acts. (An end on another bone, such as a serratus strand's
    scapular end against its thorax cylinder, comes in and out as the bones move; the spec argues those.)"""
    wraps = (mujoco.mjtWrap.mjWRAP_SPHERE, mujoco.mjtWrap.mjWRAP_CYLINDER)
    found = []
    for tendon in range(model.ntendon):
        first, count = model.tendon_adr[tendon], model.tendon_num[tendon]
        kinds, objects = model.wrap_type[first:first + count], model.wrap_objid[first:first + count]
        for k in np.flatnonzero(np.isin(kinds, wraps)):
            geom = objects[k]
            local = data.geom_xmat[geom].reshape(3, 3).T
            for end in (objects[k - 1], objects[k + 1]):  # a wrap always sits between two sites
                if model.site_bodyid[end] != model.geom_bodyid[geom]:
                    continue
                offset = local @ (data.site_xpos[end] - data.geom_xpos[geom])
                radial = offset if kinds[k] == mujoco.mjtWrap.mjWRAP_SPHERE else offset[:2]
                if np.linalg.norm(radial) < model.geom_size[geom, 0]:
                    found.append(f"{model.tendon(tendon).name}: {model.site(end).name} inside {model.geom(geom).name}")
    return found


# Found by the test below when it was written (session 11), not yet fixed: the inferior serratus strand's rib origin
# lies inside its thorax cylinder, so the strand runs straight in every pose instead of round the chest wall. The
# test fails once it is fixed, so that this entry goes too.
KNOWN_DEAD_WRAPS = {f"serratus_anterior_inferior_{side}: serratus_anterior_inferior_origin_{side} inside "
                    f"thorax_cylinder_inferior_{side}" for side in ("r", "l")}


@pytest.mark.parametrize("name", ["shoulder.xml", "shoulder-no-ligaments.xml"])
def test_no_path_end_lies_inside_its_wrap(name: str) -> None:
    """MuJoCo skips a wrap whose end lies inside the geom, silently: the path then runs straight through the bone
    the wrap stands for (session 11's first subscapularis strands, whose insertions lay inside their sphere, ran
    10-15 mm through the humerus). Only KNOWN_DEAD_WRAPS do."""
    path = built(name)
    model = mujoco.MjModel.from_xml_path(str(path))
    assert set(_ends_inside_wraps(model, reference_data(model, report_beside(path).reference_key))) == KNOWN_DEAD_WRAPS


def test_an_end_moved_inside_its_wrap_is_found() -> None:
    """The check above finds an end placed inside its wrap: the first subscapularis strand's insertion moved onto
    the centre of the sphere it wraps."""
    path = built("shoulder.xml")
    model = mujoco.MjModel.from_xml_path(str(path))
    tendon = model.tendon("subscapularis_superior_r").id
    first, count = model.tendon_adr[tendon], model.tendon_num[tendon]
    geom = next(o for t, o in zip(model.wrap_type[first:first + count], model.wrap_objid[first:first + count])
                if t == mujoco.mjtWrap.mjWRAP_SPHERE)
    insertion = model.site(model.wrap_objid[first + count - 1]).name
    spec = mujoco.MjSpec.from_file(str(path))
    spec.site(insertion).pos = model.geom_pos[geom]  # both in the humerus frame
    moved = spec.compile()
    data = reference_data(moved, report_beside(path).reference_key)
    found = set(_ends_inside_wraps(moved, data)) - KNOWN_DEAD_WRAPS
    assert found == {f"subscapularis_superior_r: {insertion} inside {model.geom(geom).name}"}
