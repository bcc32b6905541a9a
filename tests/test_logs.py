"""Loading and validating the school's CSV logs (each kind of bad file gives its specific error), and
the ``validate`` command that summarises them (:mod:`shipstudy.demos.validate`)."""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import KNOT, simulate_run, write_run

from shipstudy import geo
from shipstudy.__main__ import main
from shipstudy.demos import dataset_fingerprint, logs, validate
from shipstudy.errors import InputError


def edit_cell(path: Path, row: int, column: str, value: str) -> None:
    """Set one cell (0-based data row) of a CSV file, keeping every other cell's text."""
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    df.loc[row, column] = value
    df.to_csv(path, index=False, lineterminator="\n")


def edit_frame(path: Path, fn) -> None:
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    fn(df).to_csv(path, index=False, lineterminator="\n")


# Each case: (file, how to break it, strings the message must hold). Rows are 0-based here; the
# message counts data rows from 1 and names the file line (data row + 1 for the header).
CASES = {
    "renamed column": ("ShipDynamics.csv", lambda p: edit_frame(p, lambda d: d.rename(
        columns={"rudder_deg": "rudder"})), ["missing column 'rudder_deg'", "found", "'rudder'"]),
    "missing column": ("Traffic.csv", lambda p: edit_frame(p, lambda d: d.drop(columns="sog_kn")),
                       ["missing column 'sog_kn'", "expected columns: time_s, vessel_id"]),
    "non-numeric": ("ShipDynamics.csv", lambda p: edit_cell(p, 4, "sog_kn", "fast"),
                    ["data row 5 (line 6)", "column 'sog_kn'", "'fast' is not a number"]),
    "empty": ("ShipDynamics.csv", lambda p: edit_cell(p, 6, "heading_deg", ""),
              ["data row 7 (line 8)", "column 'heading_deg'", "is empty"]),
    "nan": ("Traffic.csv", lambda p: edit_cell(p, 10, "lat_deg", "NaN"),
            ["data row 11 (line 12)", "column 'lat_deg'", "not a value"]),
    "lat out of range": ("ShipDynamics.csv", lambda p: edit_cell(p, 2, "lat_deg", "95.0"),
                         ["data row 3 (line 4)", "column 'lat_deg'", "out of range", "[-90, 90]"]),
    "lon out of range": ("Traffic.csv", lambda p: edit_cell(p, 0, "lon_deg", "-190"),
                         ["data row 1 (line 2)", "column 'lon_deg'", "out of range"]),
    "duplicated time": ("ShipDynamics.csv", lambda p: edit_cell(p, 30, "time_s", "29"),
                        ["data row 31 (line 32)", "column 'time_s'", "duplicated"]),
    "time goes back": ("ShipDynamics.csv", lambda p: edit_cell(p, 30, "time_s", "12"),
                       ["data row 31 (line 32)", "column 'time_s'", "goes back from 29 to 12"]),
    "rudder out of range": ("ShipDynamics.csv", lambda p: edit_cell(p, 50, "rudder_deg", "40"),
                            ["data row 51 (line 52)", "column 'rudder_deg'", "[-35, 35]"]),
    "grade out of range": ("Log.csv", lambda p: edit_cell(p, 0, "grade_teacher_2", "11"),
                           ["data row 1 (line 2)", "column 'grade_teacher_2'", "[0, 10]"]),
    "grade not a number": ("Log.csv", lambda p: edit_cell(p, 0, "grade_teacher_1", "good"),
                           ["data row 1 (line 2)", "column 'grade_teacher_1'", "not a number"]),
    "log missing": ("Log.csv", lambda p: p.unlink(), ["file missing", "no Log entry"]),
    "log header only": ("Log.csv", lambda p: edit_frame(p, lambda d: d.iloc[:0]),
                        ["no Log entry (header only)"]),
    "log zero bytes": ("Log.csv", lambda p: p.write_text(""), ["file is empty", "no Log entry"]),
    "log of another run": ("Log.csv", lambda p: edit_cell(p, 0, "run_id", "run_999"),
                           ["column 'run_id'", "'run_999'", "the folder is 'run_001'"]),
    "too short": ("ShipDynamics.csv", lambda p: edit_frame(p, lambda d: d.iloc[:100]),
                  ["too short", "100 data rows", "at least 101"]),
    "traffic time not in dynamics": ("Traffic.csv", lambda p: edit_cell(p, 3, "time_s", "9999"),
                                     ["data row 4 (line 5)", "column 'time_s'", "time 9999",
                                      "not a time of ShipDynamics.csv"]),
    "traffic time missing": ("Traffic.csv", lambda p: edit_frame(p, lambda d: d.drop(index=41)),
                             ["vessel 'T02' has no row for time 20", "must match"]),
    "traffic duplicated": ("Traffic.csv", lambda p: edit_cell(p, 2, "time_s", "0"),
                           ["data row 3 (line 4)", "second row for time 0"]),
    "traffic missing file": ("Traffic.csv", lambda p: p.unlink(), ["Traffic.csv", "file missing"]),
    "ragged csv": ("ShipDynamics.csv",
                   lambda p: p.write_text(p.read_text().replace("\n5,", "\n5,1,", 1)),
                   ["not a readable CSV file", "line 7"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_file_gives_specific_error(tmp_path, case):
    name, breaker, expected = CASES[case]
    run_dir = write_run(tmp_path / "school", "run_001")
    breaker(run_dir / name)
    with pytest.raises(InputError) as err:
        logs.read_run(run_dir)
    message = str(err.value)
    assert f"run_001{'/'}{name}" in message.replace("\\", "/")
    for text in expected:
        assert text in message, f"{text!r} not in {message!r}"


@pytest.mark.parametrize("case", ["non-numeric", "log missing", "traffic time missing"])
def test_cli_exits_2_with_one_line(tmp_path, capsys, case):
    name, breaker, expected = CASES[case]
    root = tmp_path / "school"
    write_run(root, "run_001")
    breaker(root / "run_001" / name)
    assert main(["validate", str(root)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err and "Traceback" not in err
    assert expected[0] in err


def test_skip_bad_reports_and_counts(dataset_dir, capsys):
    edit_cell(dataset_dir / "run_002" / "ShipDynamics.csv", 8, "rudder_deg", "-50")
    (dataset_dir / "run_003" / "Log.csv").unlink()
    with pytest.raises(InputError, match="run_002"):
        logs.load_dataset(dataset_dir, progress=False)
    ds = logs.load_dataset(dataset_dir, skip_bad=True, progress=False)
    assert ds.run_ids == ["run_001"]
    assert [(s.run_id, "rudder_deg" in s.reason) for s in ds.skipped] == [("run_002", True),
                                                                         ("run_003", False)]
    assert main(["validate", str(dataset_dir), "--skip-bad"]) == 0
    out = capsys.readouterr().out
    assert re.search(r"skipped run_002: .*data row 9 \(line 10\), column 'rudder_deg'", out)
    assert re.search(r"skipped run_003: .*no Log entry", out)
    assert "skipped 2 of 3 runs" in out and "1 valid runs" in out


def test_skip_bad_with_nothing_left_is_an_error(dataset_dir):
    for run in ("run_001", "run_002", "run_003"):
        (dataset_dir / run / "Traffic.csv").unlink()
    with pytest.raises(InputError, match="no valid runs"):
        logs.load_dataset(dataset_dir, skip_bad=True, progress=False)


def test_missing_or_empty_dataset_folder(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        logs.load_dataset(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match="no run folders"):
        logs.load_dataset(tmp_path / "empty")


def test_validate_summary(dataset_dir, capsys):
    assert main(["validate", str(dataset_dir)]) == 0
    out = capsys.readouterr().out
    assert "3 valid runs" in out
    assert "rows: 450 own-ship, 900 traffic" in out
    assert "vessels per run: 2-2" in out
    assert "duration: 149-149 s" in out
    assert "kept at mean grade >= 7: 2 of 3 runs" in out  # 8.5 and exactly 7 kept, 5.5 not
    assert main(["validate", str(dataset_dir), "--threshold", "8"]) == 0
    assert "kept at mean grade >= 8: 1 of 3 runs" in capsys.readouterr().out


def test_summary_counts_by_hand(dataset_dir):
    # Three runs of 150 samples (times 0..149 s), each with two other vessels logged every second;
    # mean grades 8.5, 7 and 5.5.
    dataset = logs.load_dataset(dataset_dir, progress=False)
    assert validate.summary(dataset) == {
        "runs": 3, "skipped": 0, "own_rows": 450, "traffic_rows": 900, "vessels_min": 2,
        "vessels_max": 2, "vessels_total": 6, "duration_min_s": 149.0, "duration_max_s": 149.0,
        "threshold": 7.0, "kept": 2}
    assert validate.summary(dataset, threshold=5.5)["kept"] == 3
    assert validate.summary(dataset, threshold=9.0)["kept"] == 0


def test_reading_the_logs_imports_nothing_downstream():
    """``logs`` is upstream of ``grading`` and the rest of the stage: no import of them, not even
    one inside a function (the import circle ``grading`` <-> ``logs`` stays gone)."""
    import ast

    tree = ast.parse(Path(logs.__file__).read_text())
    imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {f"{n.module}.{a.name}" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)
                 for a in n.names}
    downstream = ("shipstudy.demos.", "shipstudy.mdp", "shipstudy.irl", "shipstudy.agents",
                  "shipstudy.evaluation")
    assert not [m for m in imported if m and m.startswith(downstream)]


def test_projection_and_recomputed_course_speed(dataset_dir):
    """Positions come back to the simulated ones; recomputed SOG/COG match the simulation."""
    run = logs.load_dataset(dataset_dir, progress=False)["run_001"]
    sim = simulate_run(150, seed=0)
    np.testing.assert_allclose(run.own_pos, sim["own"], atol=0.05)  # 7 decimals of a degree ~ 1 cm
    np.testing.assert_allclose(run.own["speed_ms"], 9.26, atol=0.02)
    np.testing.assert_allclose(run.own["sog_calc_kn"], 9.26 / KNOT, atol=0.04)
    # On the straight first 20 s the course over ground is the heading.
    np.testing.assert_allclose(geo.wrap_relative(run.own["cog_calc_deg"][1:19] - 10.0), 0, atol=0.2)
    # The logged columns are kept beside the recomputed ones.
    assert {"cog_deg", "sog_kn", "cog_calc_deg", "sog_calc_kn"} <= set(run.own.columns)
    np.testing.assert_allclose(run.destination, sim["own"][-1], atol=0.05)


def test_traffic_aligned_on_time_whatever_the_row_order(dataset_dir):
    path = dataset_dir / "run_001" / "Traffic.csv"
    before = logs.read_run(dataset_dir / "run_001")
    edit_frame(path, lambda d: d.sample(frac=1.0, random_state=1))
    after = logs.read_run(dataset_dir / "run_001")
    assert after.vessel_ids == ("T01", "T02")
    np.testing.assert_array_equal(after.others_pos, before.others_pos)
    sim = simulate_run(150, seed=0)
    np.testing.assert_allclose(after.others_pos, sim["others"], atol=0.05)
    np.testing.assert_allclose(after.others_speed, sim["others_speed"], atol=0.02)
    np.testing.assert_allclose(geo.wrap_relative(after.others_course - sim["others_heading"]), 0,
                               atol=0.15)  # 1 cm of rounding over 5 m


def test_course_and_speed_hand_worked():
    t = np.array([0.0, 1.0, 2.0, 4.0])
    x = np.array([0.0, 5.0, 10.0, 20.0])  # due east at 5 m/s, one sample missing at t = 3
    course, speed = logs.course_and_speed(x, np.zeros(4), t)
    np.testing.assert_allclose(course, 90.0)
    np.testing.assert_allclose(speed, 5.0)
    course, speed = logs.course_and_speed(np.zeros(3), np.array([0.0, -3.0, -6.0]), t[:3])
    np.testing.assert_allclose(course, 180.0)
    np.testing.assert_allclose(speed, 3.0)


def test_heading_of_360_is_read_as_0(dataset_dir):
    edit_cell(dataset_dir / "run_001" / "ShipDynamics.csv", 0, "heading_deg", "360.00")
    run = logs.read_run(dataset_dir / "run_001")
    assert run.own["heading_deg"].iloc[0] == 0.0


def test_fingerprint_is_the_hash_of_the_run_files_and_changes_with_data(dataset_dir):
    first = dataset_fingerprint.fingerprint(dataset_dir)
    h = hashlib.sha256()  # the reference: every run file's name and bytes, runs and files in order
    for run in sorted(p for p in dataset_dir.iterdir() if p.is_dir()):
        for name in ("ShipDynamics.csv", "Traffic.csv", "Log.csv"):
            h.update(f"{run.name}/{name}\n".encode() + (run / name).read_bytes())
    assert first == h.hexdigest()
    assert dataset_fingerprint.fingerprint(dataset_dir) == first
    edit_cell(dataset_dir / "run_003" / "Log.csv", 0, "grade_teacher_1", "5.5")
    assert dataset_fingerprint.fingerprint(dataset_dir) != first


def test_cli_subprocess_exit_status(tmp_path):
    """The real command line: one line on stderr, status 2, no traceback."""
    import subprocess
    import sys

    root = tmp_path / "school"
    write_run(root, "run_001")
    edit_cell(root / "run_001" / "ShipDynamics.csv", 3, "lon_deg", "abc")
    proc = subprocess.run([sys.executable, "-m", "shipstudy", "validate", str(root)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ") and "Traceback" not in proc.stderr
    assert "data row 4 (line 5), column 'lon_deg'" in proc.stderr
