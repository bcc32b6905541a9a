"""The synthetic navigation school: channel, perception, students, teachers, files, determinism."""

from __future__ import annotations

import argparse
import json
import math
import shutil
from pathlib import Path

import gymnasium as gym
import numpy as np
import pandas as pd
import pytest
from conftest import manifest_params

import shipstudy  # noqa: F401  (registers the environment)
from shipstudy import config, features, geo, school, states
from shipstudy.demos import grading, logs
from shipstudy.errors import InputError
from shipstudy.school import generator, students, teachers, traffic, writer
from shipstudy.school.perception import predicted_features
from shipstudy.school.route import eurogeul
from shipstudy.sim import charts, dynamics, maps, world as W

SHORT_ROUTE_M = 3000.0
"""Own-ship route of the small test schools [m] (about 330 s)."""


@pytest.fixture(scope="module")
def small_school(tmp_path_factory) -> tuple[Path, dict]:
    out = tmp_path_factory.mktemp("school") / "a"
    return out, school.generate(out, n_runs=3, seed=5, progress=False, route_length_m=SHORT_ROUTE_M)


# --- the channel ---------------------------------------------------------------------------

def test_channel_polygon_loads_and_holds_the_route():
    poly = maps.channel_polygon("eurogeul")
    assert poly.ndim == 2 and poly.shape[1] == 2 and 10 <= len(poly) <= 60
    route = eurogeul()
    assert 30_000 < route.length < 50_000  # 3300-5400 s at 9.26 m/s
    assert 75 < route.bearing < 86
    assert geo.points_in_polygon(np.stack([route.west + 50 * route.axis, route.east - 50 * route.axis]),
                                 poly).all()
    rng = np.random.default_rng(0)
    for _ in range(5):
        plan = traffic.sample_plan(rng, route)
        assert geo.points_in_polygon(np.stack([plan.own_pos, plan.destination]), poly).all()
    width = maps.load_map("eurogeul")["width_m"]
    assert 1100 < width["min"] <= width["median"] < 1300  # the fairway is 1.2 km wide
    port, starboard = route.edges(5000.0)
    assert starboard - port == pytest.approx(width["min"], abs=5)


def test_map_file_is_rebuilt_from_the_chart_exactly():
    text = charts.map_text(charts.channel_section(charts.DEFAULT_CHART))
    assert text == (maps.MAPS / "eurogeul.yaml").read_text()


def test_douglas_peucker_and_clipping_on_a_hand_made_ring():
    # A 1000 x 100 strip: collinear points on the long sides, a 5 m and a 50 m bump on the top.
    top = [[x, 100.0 + (5.0 if x == 300 else 50.0 if x == 700 else 0.0)] for x in range(1000, -1, -100)]
    ring = np.array([[x, 0.0] for x in range(0, 1001, 100)] + top, float)
    kept = charts.douglas_peucker(ring, 10.0)
    assert {tuple(p) for p in kept} == {(0.0, 0.0), (1000.0, 0.0), (1000.0, 100.0), (800.0, 100.0),
                                        (700.0, 150.0), (600.0, 100.0), (0.0, 100.0)}
    square = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])
    half = charts.clip_half_plane(square, np.array([4.0, 0.0]), np.array([1.0, 0.0]))
    assert {tuple(p) for p in np.round(half, 9)} == {(4.0, 0.0), (10.0, 0.0), (10.0, 10.0), (4.0, 10.0)}
    assert charts.cross_section(square, np.array([4.0, 5.0]), np.array([0.0, 1.0])) == (-5.0, 5.0)


# --- perception and prediction against the foundation ----------------------------------------

def test_predicted_features_match_the_reference():
    rng = np.random.default_rng(3)
    G, n, per = 300, 6, 3
    others = rng.uniform(-6000, 6000, (G, n, 2))
    o_heading, o_speed = rng.uniform(0, 360, (G, n)), rng.choice([0.0, 5.0, 12.0], (G, n))
    valid = rng.random((G, n)) < 0.8
    group = np.repeat(np.arange(G), per)
    own = rng.uniform(-3000, 3000, (G * per, 2))
    heading, dest = rng.uniform(0, 360, G * per), rng.uniform(-9000, 9000, (G * per, 2))
    fast = predicted_features(own, heading, 9.26, dest, group, others, o_heading, o_speed, valid)
    ref = features.observe(np.zeros(G * per), own, heading, np.full(G * per, 9.26), dest,
                           others[group], o_heading[group], o_speed[group], valid[group])
    # The same compiled kernel as everywhere (tests/test_features_compiled.py): no tie falls another way.
    np.testing.assert_array_equal(fast[:, 2], ref[:, 3])
    np.testing.assert_allclose(fast[:, :2], ref[:, 1:3], rtol=0, atol=1e-9)
    np.testing.assert_array_equal(states.encode_many(0.0, *fast.T), states.encode_observation(ref))
    assert (ref[:, 2] < features.DCPA_CAP).mean() > 0.2  # the cases are not all trivial


def test_others_at_matches_stepping_the_world():
    rng = np.random.default_rng(4)
    dest = rng.uniform(-3000, 3000, (4, 5, 2))
    dest[:, :2] = np.nan  # two ships on straight courses, three steering for destinations
    world = W.make_world(np.zeros((4, 2)), 0.0, 9.26, np.full((4, 2), 1e4),
                         others_pos=rng.uniform(-3000, 3000, (4, 5, 2)),
                         others_heading=rng.uniform(0, 360, (4, 5)),
                         others_speed=rng.uniform(1, 12, (4, 5)), others_dest=dest)
    pos, _, speed = students.others_at(world, np.full((4, 2), [120.0, 900.0]))
    w = world
    for t in range(1, 901):
        w = W.step(w, 0.0)
        if t in (120, 900):
            e = (120, 900).index(t)
            np.testing.assert_allclose(pos[:, e], w.others_pos, atol=1e-6)
            np.testing.assert_allclose(speed[:, e], w.others_speed)


def test_prediction_follows_the_simulator_dynamics():
    world = W.make_world([[0.0, 0.0]], 30.0, 9.26, [[0.0, 9000.0]], own_rudder=2.0)
    pred = students.predict(world, 40, hold_steps=np.array([25]), dt=1.0)
    c = int(np.flatnonzero(students.CANDIDATES_DEG == 15.0)[0])
    w, rudder = world, np.array([2.0])
    for k in range(40):
        rudder = students.rate_limit(rudder, np.array([15.0 if k < 25 else 0.0]))
        w = W.step(w, rudder)
        np.testing.assert_allclose(pred["pos"][k, 0, c], w.own_pos[0], atol=1e-9)
        assert geo.wrap_heading(pred["heading"][k, 0, c]) == pytest.approx(w.own_heading[0])
    assert pred["rudder"][9, 0, c] == 15.0 and pred["rudder"][3, 0, c] == 12.0  # 2.5 deg/s


def numpy_predict(world, n_steps, hold_steps, dt):
    """The look-ahead as the NumPy functions compose it (the reference of the compiled one)."""
    C = len(students.CANDIDATES_DEG)
    pos = np.repeat(world.own_pos[:, None, :], C, axis=1)
    heading = np.repeat(world.own_heading[:, None], C, axis=1)
    yaw = np.repeat(world.own_yaw_rate[:, None], C, axis=1)
    rudder = np.repeat(world.own_rudder[:, None], C, axis=1)
    out = {"pos": [], "heading": [], "rudder": []}
    for k in range(n_steps):
        rudder = students.rate_limit(rudder, np.where((k < hold_steps)[:, None], students.CANDIDATES_DEG, 0.0), dt)
        new_heading, yaw = dynamics.nomoto_step(heading, yaw, rudder, dt)
        pos = dynamics.advance(pos, heading, new_heading, world.own_speed[:, None], dt)
        heading = new_heading
        for name, x in (("pos", pos), ("heading", heading), ("rudder", rudder)):
            out[name].append(x)
    return {k: np.stack(v) for k, v in out.items()}


@pytest.mark.parametrize("dt", [1.0, students.PLAN_DT_S])
def test_compiled_prediction_is_the_numpy_composition_bit_for_bit(dt):
    rng = np.random.default_rng(3)
    B = 50
    world = W.make_world(rng.uniform(-1e4, 1e4, (B, 2)), rng.uniform(0, 360, B), rng.uniform(3, 10, B),
                         np.zeros((B, 2)), own_rudder=rng.uniform(-35, 35, B), own_yaw_rate=rng.normal(0, 1, B))
    hold = rng.integers(0, 20, B)
    got, want = students.predict(world, 36, hold, dt), numpy_predict(world, 36, hold, dt)
    probe = world.own_heading  # where NumPy's sine is not libm's (AVX-512 builds): to rounding
    libm = all(np.sin(probe) == [math.sin(x) for x in probe])
    for name in ("pos", "heading", "rudder"):
        if libm:
            np.testing.assert_array_equal(got[name], want[name], err_msg=name)
        else:
            np.testing.assert_allclose(got[name], want[name], rtol=1e-9, err_msg=name)


def test_choose_is_greedy_at_low_temperature_and_spreads_at_high():
    score = np.array([[0.0, 0.5, 0.2]] * 4000)
    u = np.random.default_rng(0).random(4000)
    assert (students.choose(score, np.full(4000, 1e-6), u) == 1).all()
    picks = np.bincount(students.choose(score, np.full(4000, 10.0), u), minlength=3) / 4000
    np.testing.assert_allclose(picks, 1 / 3, atol=0.03)


# --- a student in the environment -------------------------------------------------------------

def test_best_student_avoids_a_head_on_ship_in_the_env():
    scenario = {"agent": {"position": [0, 0], "heading": 0, "speed": 9.26, "destination": [0, 7000]},
                "vessels": [{"position": [30, 5500], "heading": 180, "speed": 6.0}], "max_steps": 1500}
    env = gym.make("shipstudy/ShipNavigation-v0")
    env.reset(seed=0, options={"scenario": scenario})
    ctrl = students.StudentController(school.best_student_skill(), 0)
    closest = np.inf
    for _ in range(1500):
        _, _, terminated, truncated, info = env.unwrapped.step_rudder(ctrl.control(env))
        closest = min(closest, info["min_distance"])
        if terminated or truncated:
            break
    assert info["arrived"] and not info["collided"]
    assert closest > 300.0  # without steering it would pass at 30 m


# --- teachers and files ------------------------------------------------------------------------

def test_teachers_mark_what_they_see():
    t = np.arange(600.0)
    track = np.stack([np.zeros_like(t), 9.26 * t], axis=-1)
    far = np.full((600, 1, 2), 5000.0)
    clean = teachers.run_metrics(track, np.zeros(600), far, None)
    assert (clean.collisions, clean.path_efficiency, clean.rudder_rate) == (0, 1.0, 0.0)
    assert teachers.mark(clean) == 10.0
    crash = teachers.run_metrics(track, np.zeros(600), track[:, None, :] + [100.0, 0.0], None)
    assert crash.collisions == 1 and crash.min_distance_m == pytest.approx(100.0)
    assert teachers.mark(crash) == pytest.approx(10.0 - 4.0 - 3.0 - 2.0)  # collision, close pass, close time
    g = teachers.grades(np.array([10.0, 6.3, 0.0]), [teachers.Teacher(0.5, 0.0), teachers.Teacher(-0.3, 0.0)],
                 np.random.default_rng(0))
    np.testing.assert_array_equal(g, [[10.0, 9.5], [7.0, 6.0], [0.5, 0.0]])


def test_course_speed_and_csv_text_match_pandas(tmp_path):
    t = np.arange(5.0)
    pos = np.stack([6.0 * t * np.sin(np.radians(60)), 6.0 * t * np.cos(np.radians(60))], axis=-1)
    cog, sog = writer.course_speed(pos, np.zeros(5))
    np.testing.assert_allclose(cog, 60.0)
    np.testing.assert_allclose(sog, 6.0 / writer.KNOT_M_S)
    still_cog, still_sog = writer.course_speed(np.zeros((5, 2)), np.full(5, 123.0))
    assert (still_cog == 123.0).all() and (still_sog == 0.0).all()
    cols = {"time_s": ["0", "1"], "vessel_id": ["T01", "T02"], "lat_deg": ["51.9000000", "-0.0000010"]}
    assert writer.csv_text(cols) == pd.DataFrame(cols).to_csv(index=False, lineterminator="\n")
    # What write_dynamics formats: rudder with two decimals and no negative zero, headings in [0, 360).
    path = tmp_path / "ShipDynamics.csv"
    writer.write_dynamics(path, np.zeros((3, 2)), np.array([359.999, -0.001, 12.3]),
                          np.array([-0.0001, 2.005, 359.999]))
    written = pd.read_csv(path, dtype=str)
    assert written["rudder_deg"].tolist() == ["0.00", "2.00", "360.00"]
    assert written["heading_deg"].tolist() == ["0.00", "0.00", "12.30"] == written["cog_deg"].tolist()


# --- the generated school ----------------------------------------------------------------------

def test_same_seed_same_bytes_other_seed_other_runs(small_school, tmp_path):
    first, _ = small_school
    again = tmp_path / "b"
    school.generate(again, n_runs=3, seed=5, progress=False, route_length_m=SHORT_ROUTE_M)
    files = sorted(p.relative_to(first) for p in first.rglob("*") if p.is_file())
    assert len(files) == 3 * 3 + 1
    for f in files:
        assert (first / f).read_bytes() == (again / f).read_bytes(), f
    other = tmp_path / "c"
    school.generate(other, n_runs=3, seed=6, progress=False, route_length_m=SHORT_ROUTE_M)
    name = "run_001/ShipDynamics.csv"
    assert (other / name).read_bytes() != (first / name).read_bytes()


def test_runs_follow_the_contract_and_stay_in_the_channel(small_school):
    out, summary = small_school
    route, poly = eurogeul(), maps.channel_polygon("eurogeul")
    for run_dir in sorted(out.glob("run_*")):
        dyn = pd.read_csv(run_dir / "ShipDynamics.csv")
        tra = pd.read_csv(run_dir / "Traffic.csv")
        log = pd.read_csv(run_dir / "Log.csv")
        assert list(dyn.columns) == ["time_s", "lat_deg", "lon_deg", "cog_deg", "sog_kn", "heading_deg",
                                     "rudder_deg", "engine_order"]
        assert list(tra.columns) == ["time_s", "vessel_id", "lat_deg", "lon_deg", "cog_deg", "sog_kn"]
        assert list(log.columns) == ["run_id", "student_id", "grade_teacher_1", "grade_teacher_2"]
        assert (dyn["time_s"].to_numpy() == np.arange(len(dyn))).all()
        straight = SHORT_ROUTE_M / dynamics.OWN_SPEED
        assert straight - 60 < len(dyn) < 1.3 * straight
        assert dyn["rudder_deg"].abs().max() <= 35 and dyn["sog_kn"].between(17.0, 18.1).all()
        assert (np.abs(np.diff(dyn["rudder_deg"])) <= students.RUDDER_RATE_DEG_S + 0.011).all()
        x, y = geo.to_local(dyn["lat_deg"].to_numpy(), dyn["lon_deg"].to_numpy())
        inside = geo.points_in_polygon(np.stack([x, y], axis=-1), poly)
        assert inside.mean() > 0.9
        along, _ = route.coordinates(np.stack([x, y], axis=-1))
        assert along[-1] - along[0] > SHORT_ROUTE_M - dynamics.ARRIVAL_RADIUS - 10  # arrived
        assert len(tra) == len(dyn) * tra["vessel_id"].nunique()
        assert (tra.groupby("vessel_id")["time_s"].apply(list).map(len) == len(dyn)).all()
        grades = log[["grade_teacher_1", "grade_teacher_2"]].to_numpy()
        assert ((grades >= 0) & (grades <= 10) & (grades * 2 % 1 == 0)).all()
    manifest = json.loads((out / school.MANIFEST).read_text())
    assert manifest["params"]["seed"] == 5 and manifest["runs"] == ["run_001", "run_002", "run_003"]
    rows = sum(len(pd.read_csv(d / "ShipDynamics.csv")) for d in out.glob("run_*"))
    assert summary["rows_dynamics"] == rows


def test_the_loader_accepts_the_school(small_school):
    out, _ = small_school
    dataset = logs.load_dataset(out, trajectory_length=100, progress=False)
    assert len(dataset) == 3


QUICK_SCHOOL_KEPT = 14
"""Runs of the quick profile's school (24 runs, seed 0) at mean grade >= 7, as its seed gives them
(13 of 24, 54 %; the thesis kept 68 of 135, 50 %). A change to the students, the teachers or the
traffic moves it: check the new share is still like the thesis's, then update it."""


def test_the_quick_school_keeps_what_its_seed_gives(tmp_path):
    prof = config.profile("quick")
    summary = school.generate(tmp_path / "s", n_runs=prof.n_runs, seed=prof.seed, progress=False)
    grades = np.array([pd.read_csv(d / "Log.csv")[["grade_teacher_1", "grade_teacher_2"]].to_numpy()[0]
                       for d in sorted((tmp_path / "s").glob("run_*"))])
    kept = grading.is_kept(grading.mean_grade(grades[:, 0], grades[:, 1]), prof.grade_threshold)
    assert len(grades) == prof.n_runs and kept.sum() == QUICK_SCHOOL_KEPT
    assert summary["share_mean_grade_ge_7"] == round(kept.mean(), 3)  # the summary from the files
    assert summary["runs_not_finished"] == 0
    assert grades.std() > 0.5  # students differ
    assert 1 <= summary["n_runs"] - summary["n_students"] <= 3  # some students sail twice


# --- ensure_dataset and the command line -------------------------------------------------------

def fake_generator(calls: list, record):
    """A stand-in for ``generator.generate``: writes only the manifest, appends ``record(n_runs, seed)``."""

    def generate(out, n_runs, seed, progress=True, **kw):
        calls.append(record(n_runs, seed))
        Path(out).mkdir(parents=True, exist_ok=True)
        params = manifest_params(n_runs, seed, kw.get("navigation", "channel"))
        (Path(out) / school.MANIFEST).write_text(json.dumps({"params": params, "runs": []}))
        return {"n_runs": n_runs, "n_students": n_runs, "rows_dynamics": 0, "rows_traffic": 0,
                "length_s": {"mean": 0, "min": 0, "max": 0}, "grade_mean": 0.0,
                "share_mean_grade_ge_7": 0.0, "runs_with_collision": 0, "min_distance_m_median": 0.0}

    return generate


def test_ensure_dataset_regenerates_only_its_own_stale_data(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(generator, "generate", fake_generator(calls, lambda n_runs, seed: (n_runs, seed)))
    prof = config.profile("quick")
    target = tmp_path / "raw"
    assert school.ensure_dataset(prof, target) == target and calls == [(prof.n_runs, prof.seed)]
    school.ensure_dataset(prof, target)
    assert len(calls) == 1  # fresh: reused
    school.ensure_dataset(config.Profile(name="other", n_runs=7), target)
    assert calls[-1] == (7, 0)  # stale: regenerated
    real = tmp_path / "real"
    (real / "run_A").mkdir(parents=True)
    (real / "run_A" / "Log.csv").write_text("mine\n")
    assert school.ensure_dataset(prof, real) == real and len(calls) == 2
    assert (real / "run_A" / "Log.csv").read_text() == "mine\n"


def test_generate_refuses_a_folder_of_other_files(tmp_path):
    (tmp_path / "run_001").mkdir()
    with pytest.raises(InputError, match="not written by the school generator"):
        school.generate(tmp_path, n_runs=1, progress=False, route_length_m=SHORT_ROUTE_M)


def test_command_line_checks_its_arguments(tmp_path):
    parser = argparse.ArgumentParser()
    school.add_arguments(parser)
    with pytest.raises(InputError, match="--runs"):
        school.run(parser.parse_args(["--out", str(tmp_path), "--runs", "0"]))
    args = parser.parse_args(["--out", str(tmp_path / "x"), "--runs", "1", "--route-km", "1.5",
                              "--quiet"])
    assert school.run(args) == 0 and (tmp_path / "x" / "run_001" / "Traffic.csv").exists()


def test_a_school_made_by_other_code_is_stale(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(generator, "generate", fake_generator(calls, lambda *_: generator.code_fingerprint()))
    prof, target = config.profile("quick"), tmp_path / "raw"
    school.ensure_dataset(prof, target)
    school.ensure_dataset(prof, target)
    assert len(calls) == 1
    # the same package with one student-model line changed: another fingerprint, so regenerated
    package = tmp_path / "copy" / "shipstudy"
    shutil.copytree(Path(generator.__file__).resolve().parent.parent, package,
                    ignore=shutil.ignore_patterns("__pycache__"))
    copied = package / "school" / "generator.py"
    monkeypatch.setattr(generator, "__file__", str(copied))
    assert generator.code_fingerprint() == calls[0]  # a copy of the same code: the same
    edited = package / "school" / "students.py"
    edited.write_text(edited.read_text() + "\n# an edit\n")
    assert generator.code_fingerprint() != calls[0]
    school.ensure_dataset(prof, target)
    assert len(calls) == 2
