"""The scapulohumeral rhythm numbers: angles read on the way up, GH:ST, the in-vivo reference."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from builds import built, without_scapula_pairs
from shoulder_runtime.anatomy.isb_landmarks import LANDMARKS_RIGHT
from shoulder_runtime.experiments import cli as experiments
from shoulder_runtime.experiments import rhythm, rhythm_report
from shoulder_runtime.model.index import reference_data
from shoulder_runtime.model.report import report_beside
from shoulder_runtime.model.skeleton import Skeleton


def test_gh_st_ratio_reads_the_way_up_between_30_degrees_and_the_top() -> None:
    up = np.linspace(0.0, 100.0, 101)
    elevation = np.concatenate([up, up[::-1][1:]])  # up to 100 deg and back down
    gh, st = elevation * 2.0 / 3.0, elevation / 3.0
    st[len(up):] = 0.0  # what happens on the way down must not count
    assert rhythm.gh_st_ratio(elevation, gh, st) == pytest.approx(2.0)
    assert rhythm.at_elevation(elevation, st, 60.0) == pytest.approx(20.0)
    assert math.isnan(rhythm.at_elevation(elevation, st, 120.0))
    assert math.isnan(rhythm.gh_st_ratio(elevation[:41], gh[:41], st[:41]))  # tops out at 40 deg


def test_in_vivo_reference_ratio_is_the_transcribed_curves_change() -> None:
    # Ludewig 2009 coronal abduction: GH 8.6 -> 74.3 deg, upward rotation 15.6 -> 46.4 deg over HT 30 -> 120 deg.
    reference = rhythm.reference_rhythm("abduction")
    assert reference["gh_st_ratio"] == pytest.approx((74.3 - 8.6) / (46.4 - 15.6))
    assert reference["at"]["upward_rotation_deg"]["90"] == pytest.approx(36.5)


def test_report_says_what_holds_the_scapula_from_the_compiled_contacts() -> None:
    """The 'what makes the difference' text follows the model's scapulothoracic contact, not a fixed sentence:
    a model with scapula-rib pairs and one without them give the two texts, each with the measured depth."""
    path = built("shoulder.xml")
    report = report_beside(path)
    side = report.sides[0].label
    scapula = report.side(side).bone("scapula")
    measured = [{scapula: 1.25}, {scapula: 4.06}]
    for model, contact in ((mujoco.MjModel.from_xml_path(str(path)), True), (without_scapula_pairs(path, side), False)):
        condition = experiments.scapula_on_thorax(model, report, "estimated", side, measured)
        assert condition["deepest_scapula_mm"] == 4.06 and bool(condition["geoms"]) == contact
        text = " ".join(rhythm_report.scapula_contact_lines({"with": condition, "without": condition}))
        assert "4.1 mm into the rib hull" in text
        assert ("contact keeps the scapula out of the rib cage" in text) == contact
        assert (f"{len(condition['geoms'])} contact geoms on `{scapula}`" in text) == contact
        assert ("no scapulothoracic contact" in text) == (not contact)
        assert "later issue" not in text and "sinks into the thorax" not in text
        assert f"the side's {condition['ligaments']} ligaments and the recruited muscles" in text
    free = built("shoulder-no-ligaments.xml")
    unbound = experiments.scapula_on_thorax(mujoco.MjModel.from_xml_path(str(free)), report_beside(free),
                                            "no-ligaments", side, measured)
    assert "the recruited muscles (no ligaments in this model)" in " ".join(
        rhythm_report.scapula_contact_lines({"without": unbound}))
    outside = experiments.scapula_on_thorax(mujoco.MjModel.from_xml_path(str(path)), report, "x", side, [{scapula: 0.0}])
    assert "stayed outside the rib hull" in " ".join(rhythm_report.scapula_contact_lines({"with": outside}))
    unmeasured = experiments.scapula_on_thorax(mujoco.MjModel.from_xml_path(str(path)), report, "x", side, [])
    assert "not measured" in " ".join(rhythm_report.scapula_contact_lines({"with": unmeasured}))


def test_tilt_read_near_the_scapulas_gimbal_lock_is_flagged_per_trial() -> None:
    """A raise whose upward rotation nears 90 deg (0.7 x HT: 84 deg at HT 120) flags the tilt read there."""
    elevation = np.linspace(0.0, 140.0, 141)
    series = {name: np.zeros_like(elevation) for name in rhythm.ANGLES}
    series |= {rhythm.ELEVATION: elevation, "st_upward_rotation": 0.7 * elevation}
    flags = rhythm.trial_rhythm(series)["near_lock"]["posterior_tilt_deg"]
    assert flags == {"30": False, "60": False, "90": False, "120": True}
    assert not rhythm.near_lock(math.nan) and rhythm.near_lock(-80.0) and not rhythm.near_lock(74.0)


def _plane(near_without: dict[str, int]) -> dict:
    """A rhythm plane's metrics as metrics.json holds them, every number 1, with `near_without` lock counts."""
    elevations = [str(e) for e in rhythm.ELEVATIONS_DEG]
    scalar = {"with": 1.0, "with_std": 1.0, "without": 1.0, "without_std": 1.0, "p": 0.5, "in_vivo": 1.0,
              "with_n": 8, "without_n": 8}
    per_elevation = {key: {e: 1.0 for e in elevations} for key in ("with", "with_std", "without", "without_std",
                                                                    "p", "in_vivo")}
    return ({key: dict(scalar) for key in ("max_elevation_deg", "gh_st_ratio", "gh_change_deg", "st_change_deg",
                                           "gh_axial_change_deg")}
            | {key: per_elevation for key in rhythm.METRIC_ANGLES}
            | {"trials_run": 8, "near_lock": {"posterior_tilt_deg": {"with": {e: 0 for e in elevations},
                                                                     "without": near_without},
                                              "margin_deg": rhythm.LOCK_MARGIN_DEG}})


def test_gh_axial_rotation_read_near_its_sequences_lock_is_flagged_and_explained() -> None:
    """X-Z'-Y'' locks where GH flexion out of the scapular plane nears 90 deg: the axial rotation read there is
    flagged per trial and the report says why, apart from the scapula's note."""
    elevation = np.linspace(0.0, 140.0, 141)
    series = {name: np.zeros_like(elevation) for name in rhythm.ANGLES}
    series |= {rhythm.ELEVATION: elevation, "gh_xzy_flexion": 0.7 * elevation}
    trial = rhythm.trial_rhythm(series)
    assert trial["near_lock"]["gh_xzy_axial_rotation_deg"] == {"30": False, "60": False, "90": False, "120": True}
    assert trial["near_lock"]["posterior_tilt_deg"] == {"30": False, "60": False, "90": False, "120": False}
    plane = _plane({e: 0 for e in ("30", "60", "90", "120")})
    plane["near_lock"]["gh_xzy_axial_rotation_deg"] = {"with": {"30": 0, "60": 0, "90": 0, "120": 2},
                                                       "without": {"30": 0, "60": 0, "90": 0, "120": 0}}
    rows = rhythm_report._plane_rows("flexion", plane)
    axial = [row for row in rows if row.startswith("| GH axial rotation") and " at HT 120" in row]
    assert len(axial) == 1 and "(gimbal lock: 2 of 8 trials)" in axial[0]
    note = " ".join(rhythm_report._lock_note("flexion", plane))
    assert "says little about the humerus's turn" in note and "not a measure of tilt" not in note


def test_report_marks_tilt_cells_read_near_gimbal_lock_and_says_why() -> None:
    flagged = _plane({"30": 0, "60": 0, "90": 3, "120": 8})
    rows = rhythm_report._plane_rows("flexion", flagged)
    tilt = {row.split(" at HT ")[1].split("°")[0]: row for row in rows if row.startswith("| scapular posterior tilt")}
    assert "(gimbal lock: 8 of 8 trials)" in tilt["120"].split("|")[5]  # the without-ligaments cell
    assert "(gimbal lock: 3 of 8 trials)" in tilt["90"] and "gimbal" not in tilt["60"]
    assert all("gimbal" not in row for row in rows if not row.startswith("| scapular posterior tilt"))
    assert "is not a measure of tilt" in " ".join(rhythm_report._lock_note("flexion", flagged))
    assert rhythm_report._lock_note("flexion", _plane({e: 0 for e in ("30", "60", "90", "120")})) == []


def test_what_bounds_the_girdle_follows_each_conditions_ligaments_and_contact() -> None:
    """Not 'the ligaments alone': the text names the ligaments, muscles and scapula-rib contact each model has."""
    text = rhythm_report._bounds({"with": {"ligaments": 9, "geoms": ["a"], "model": "estimated"},
                                  "without": {"ligaments": 0, "geoms": [], "model": "no-ligaments"}})
    assert text == ("with ligaments (`estimated`), 9 ligaments per side, the muscles and the scapulothoracic contact "
                    "(toward the ribs only) bound SC, AC and GH; without ligaments (`no-ligaments`), the muscles "
                    "bound SC, AC and GH")
    assert "alone" not in text


def test_thorax_axes_in_the_world_are_written_from_the_rotation() -> None:
    """The ISB paragraph's 'y -> +z' comes from the model's thorax pose, not a fixed euler [90, 0, 0]."""
    assert rhythm_report._axes([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]) == "x -> +x, y -> +z, z -> -y"
    assert rhythm_report._axes(np.eye(3).tolist()) == "x -> +x, y -> +y, z -> +z"
    c, s = math.cos(math.radians(10)), math.sin(math.radians(10))
    assert rhythm_report._axes([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).startswith("x -> (0.985, 0.174, 0.000)")


def test_figure_curves_leave_out_protraction_and_tilt_near_the_lock() -> None:
    elevation = np.linspace(0.0, 140.0, 141)
    series = {name: np.full_like(elevation, 5.0) for name in rhythm.ANGLES}
    series |= {rhythm.ELEVATION: elevation, "st_upward_rotation": 0.7 * elevation}
    curves = rhythm.trial_rhythm(series)["curves"]
    locked = np.abs(0.7 * rhythm.GRID_DEG) > 90.0 - rhythm.LOCK_MARGIN_DEG
    reached = rhythm.GRID_DEG <= 140.0
    for name in rhythm.LOCKED_CURVES["st_upward_rotation"]:
        assert np.all(np.isnan(curves[name][locked])) and np.all(curves[name][~locked & reached] == 5.0)
    assert np.all(curves["sc_elevation"][reached] == 5.0)  # other angles are drawn everywhere
    assert np.all(curves["gh_xzy_axial_rotation"][reached] == 5.0)  # its own sequence's middle angle stayed at 5


def test_a_raise_that_passed_near_the_lock_stays_flagged_after_it() -> None:
    """Upward rotation 0.8 x HT up to 84 deg at HT 105, then down to 70 by HT 140: from HT 95 (76 deg) on, tilt stays
    flagged, at HT 120 with an upward rotation of 78 deg as at HT 97."""
    elevation = np.linspace(0.0, 140.0, 141)
    upward = np.where(elevation <= 105.0, 0.8 * elevation, 84.0 - 0.4 * (elevation - 105.0))
    series = {name: np.full_like(elevation, 5.0) for name in rhythm.ANGLES}
    series |= {rhythm.ELEVATION: elevation, "st_upward_rotation": upward}
    trial = rhythm.trial_rhythm(series)
    assert trial["at"]["upward_rotation_deg"]["120"] == pytest.approx(78.0)
    assert trial["near_lock"]["posterior_tilt_deg"] == {"30": False, "60": False, "90": False, "120": True}
    tilt = trial["curves"]["st_posterior_tilt"]
    assert np.all(np.isnan(tilt[(rhythm.GRID_DEG >= 95.0) & (rhythm.GRID_DEG <= 140.0)]))
    assert np.all(tilt[rhythm.GRID_DEG <= 90.0] == 5.0)


def test_in_vivo_humerus_rotates_externally_on_the_scapula_as_the_arm_rises_in_flexion() -> None:
    """Ludewig et al. 2009's GH axial rotation (X-Z'-Y'', + internal as anatomy.isb names it): in flexion the
    humerus turns externally by tens of degrees from 30 to 120 deg of elevation, in abduction it stays within a few."""
    flexion = rhythm.reference_rhythm("flexion")["at"]["gh_xzy_axial_rotation_deg"]
    abduction = rhythm.reference_rhythm("abduction")["at"]["gh_xzy_axial_rotation_deg"]
    assert flexion["120"] - flexion["30"] == pytest.approx(-40.7)
    assert abs(abduction["120"] - abduction["30"]) < 10.0
    assert rhythm.reference_rhythm("flexion")["gh_axial_change_deg"] == pytest.approx(-40.7)


def test_the_tips_lever_about_the_humerus_long_axis_is_read_in_the_world_alike_on_both_sides() -> None:
    """rhythm.tip_off_long_axis_m against the same distance taken in world coordinates from the epicondyles
    (isb_landmarks.LANDMARKS_RIGHT, mirrored on the left), on both sides of the default model."""
    path = built("shoulder.xml")
    model, report = mujoco.MjModel.from_xml_path(str(path)), report_beside(path)
    skeleton = Skeleton.of(model, report)
    data = reference_data(model, report.reference_key)  # positions computed
    levers = []
    for side, arm in skeleton.arms.items():
        humerus = arm.bodies["humerus"]
        mirror = np.array([1.0, 1.0, arm.lateral])
        epicondyles = [data.xpos[humerus] + data.xmat[humerus].reshape(3, 3) @ (LANDMARKS_RIGHT["humerus"][name] * mirror)
                       for name in ("EL", "EM")]
        centre = data.xanchor[arm.glenohumeral]
        axis = centre - 0.5 * (epicondyles[0] + epicondyles[1])
        offset = data.site_xpos[arm.tip_site] - centre
        expected = np.linalg.norm(np.cross(offset, axis / np.linalg.norm(axis)))
        levers.append(rhythm.tip_off_long_axis_m(skeleton, data, side))
        assert levers[-1] == pytest.approx(expected, abs=1e-9)
    assert len(levers) == 2 and levers[0] == pytest.approx(levers[1], abs=1e-6) and 0.0 < levers[0] < 0.05
