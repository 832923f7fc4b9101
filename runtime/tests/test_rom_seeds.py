"""tools/rom_seeds.py: ROM runs as JSON lines, read as rom_protocol reads them, and the comparison of two planners."""

from __future__ import annotations

import json

import pytest

from builds import built, tool

pytestmark = pytest.mark.filterwarnings("ignore:.*ended .* from its target:UserWarning")


def test_compare_pairs_the_seeds_both_ran_and_signs_the_change() -> None:
    rs = tool("rom_seeds")
    rows = [{"name": n, "protocol": "shoulder", "direction": "flexion", "settings": "quick", "seed": s, "rom": r}
            for n, s, r in (("a", 0, 100.0), ("a", 1, 110.0), ("a", 2, 500.0), ("b", 0, 120.0), ("b", 1, 140.0))]
    (line,) = rs.compare(rows, "a", "b")
    assert line["seeds"] == [0, 1]  # seed 2 only one of them ran
    assert line["a"] == pytest.approx(105.0) and line["b"] == pytest.approx(130.0)
    assert line["change"] == pytest.approx(25.0) and 0.0 < line["p"] < 1.0
    assert rs.compare(rows, "b", "a")[0]["change"] == pytest.approx(-25.0)


def test_a_run_row_is_its_stages_settled_elevation(tmp_path) -> None:
    rs = tool("rom_seeds")
    log = tmp_path / "rows.jsonl"
    path = built("shoulder.xml")
    assert rs.main(["run", str(path), "--name", "smoke", "--settings", "smoke", "--directions", "abduction",
                    "extension", "--seeds", "0", "--log", str(log)]) == 0
    rows = [json.loads(line) for line in log.read_text().splitlines()]
    assert [(r["direction"], r["seed"], r["protocol"]) for r in rows] == [("abduction", 0, "shoulder"),
                                                                          ("extension", 0, "shoulder")]
    for row in rows:
        assert len(row["settled"]) == 1 and row["rom"] == max(row["settled"])
        assert 10.0 < row["rom"] < 120.0  # the smoke stage (90 or 45 deg) moves the arm off the side, not past it


def test_angles_and_hold_replace_the_settings_stages(tmp_path) -> None:
    rs = tool("rom_seeds")
    log = tmp_path / "rows.jsonl"
    assert rs.main(["run", str(built("shoulder.xml")), "--name", "steps", "--settings", "smoke", "--directions",
                    "flexion", "--seeds", "0", "--angles", "30", "60", "--hold", "0.2", "--final-hold", "0.4",
                    "--log", str(log)]) == 0
    (row,) = [json.loads(line) for line in log.read_text().splitlines()]
    assert row["angles"] == [30.0, 60.0] and row["hold_s"] == 0.2 and row["final_hold_s"] == 0.4
    assert len(row["settled"]) == 2
    assert row["settled"][1] > row["settled"][0]  # the second, higher stage raises the arm further


def test_compare_refuses_one_name_run_with_different_holds() -> None:
    rs = tool("rom_seeds")
    rows = [{"name": n, "protocol": "shoulder", "direction": "flexion", "settings": "full", "seed": s, "rom": 150.0,
             "hold_s": 0.8, "final_hold_s": final} for n, s, final in (("a", 0, 0.8), ("a", 1, 2.4), ("b", 0, 2.4))]
    with pytest.raises(ValueError, match="different holds"):
        rs.compare(rows, "a", "b")
    (line,) = rs.compare([r for r in rows if r["seed"] == 0], "a", "b")
    assert line["holds_s"] == {"a": (0.8, 0.8), "b": (0.8, 2.4)}
