"""Expert demonstrations: actions from rudder windows, features against a per-sample reference,
trajectories, mirroring, the split and the artifact."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import write_dataset, write_run

from shipstudy import config, features, states
from shipstudy.demos import analysis, demonstrations as dm, logs


def test_actions_from_hand_built_rudder_sequence():
    # Rudder windows (values -27 -15 -6 0 6 15 27, edges at the midpoints 3, 10.5, 21 by |x|,
    # an |x| on an edge staying in the inner window):
    rudder = [0, 0, 6, 6, 15, 27, 27, 15, 0, -27, -27, 3.0, 3.1, 2.0, -3.0, -3.1]
    window = [3, 3, 4, 4, 5, 6, 6, 5, 3, 0, 0, 3, 4, 3, 3, 2]
    np.testing.assert_array_equal(states.feature_windows(np.array(rudder, float), 0, 0, 0)[:, 0],
                                  window)
    # up = starboard 2, down = port 0, same = keep 1; jumps of 2 or 3 windows count as one step.
    expected = [1, 2, 1, 2, 2, 1, 0, 0, 0, 1, 2, 2, 0, 1, 0]
    np.testing.assert_array_equal(dm.rudder_actions(rudder), expected)
    assert dm.rudder_actions([5.0]).shape == (0,)


def test_run_features_match_per_sample_reference(dataset_dir):
    """The thesis's features: destination the run's last position, ships alone; the study's: the
    centreline route's active waypoint (the switch rule replayed) and the chart's channel."""
    from shipstudy.sim import maps, routes

    run = logs.read_run(dataset_dir / "run_001")
    own = run.own
    thesis, channel = dm.run_features(run, "thesis"), dm.run_features(run, "channel")
    west, east = maps.centreline(dm.EXERCISE_MAP)
    waypoints = routes.with_start(run.own_pos[0], routes.centreline_route(west, east, run.own_pos[0], run.own_pos[-1]))
    active = routes.replay(waypoints, run.own_pos)
    assert active[0] == 1 and active[-1] == len(waypoints) - 1 and (np.diff(active) >= 0).all()
    polygon = maps.channel_polygon(dm.EXERCISE_MAP)
    for t in range(0, run.n_samples, 7):
        args = (own["rudder_deg"].iloc[t], run.own_pos[t], own["heading_deg"].iloc[t], own["speed_ms"].iloc[t])
        others = (run.others_pos[t], run.others_course[t], run.others_speed[t])
        ref = features.observe(*args, run.own_pos[-1], *others)
        np.testing.assert_allclose(thesis[t], ref, rtol=1e-12, atol=1e-9)
        ref = features.observe(*args, waypoints[active[t]], *others, channel=polygon)
        np.testing.assert_allclose(channel[t], ref, rtol=1e-12, atol=1e-6)
    assert (channel[:, 2] <= thesis[:, 2] + 1e-9).all()  # the edge only adds dangers


def test_run_samples_drop_the_last_sample(dataset_dir):
    run = logs.read_run(dataset_dir / "run_001")
    phi, s, a = dm.run_samples(run)
    assert phi.shape == (149, 4) and s.shape == a.shape == (149,)
    np.testing.assert_array_equal(s, states.encode_observation(dm.run_features(run)[:-1]))
    # The action is the rudder-window step to the next sample's state.
    w = states.window_indices(states.encode_observation(dm.run_features(run)))[:, 0]
    np.testing.assert_array_equal(a, np.sign(np.diff(w)) + 1)


def test_cut_trajectories_and_remainder():
    s, a = np.arange(250), np.arange(250) % 3
    traj, rest = dm.cut_trajectories(s, a, 100)
    assert traj.shape == (2, 100, 2) and rest == 50
    np.testing.assert_array_equal(traj[1, :, 0], np.arange(100, 200))
    np.testing.assert_array_equal(traj[1, :, 1], np.arange(100, 200) % 3)
    traj, rest = dm.cut_trajectories(s[:99], a[:99], 100)
    assert traj.shape == (0, 100, 2) and rest == 99


def test_mirroring_twice_is_identity_and_swaps_sides():
    rng = np.random.default_rng(0)
    traj = np.stack([rng.integers(0, states.N_STATES, (5, 100)), rng.integers(0, 3, (5, 100))], -1)
    once = dm.mirror_trajectories(traj)
    np.testing.assert_array_equal(dm.mirror_trajectories(once), traj)
    np.testing.assert_array_equal(once[..., 1], 2 - traj[..., 1])
    v, m = states.decode_many(traj[..., 0]), states.decode_many(once[..., 0])
    np.testing.assert_array_equal(m, v * [-1, -1, 1, -1])


def test_mirrored_scene_gives_mirrored_features(tmp_path):
    """A run reflected east-west has the mirrored rudder, destination angle and D_CPA features (the
    thesis's features: the reflected run lies elsewhere on the chart, so its channel differs)."""
    run = logs.read_run(write_run(tmp_path, "run_001", seed=4))
    twin = logs.read_run(write_run(tmp_path / "m", "run_001", seed=4, mirror=True))
    phi, phi_m = dm.run_features(run, "thesis"), dm.run_features(twin, "thesis")
    expected = dm.mirror_features(phi)
    np.testing.assert_allclose(phi_m[:-2, :3], expected[:-2, :3], atol=0.2)  # cm rounding
    # The max-D_CPA angle is mirrored too, except where a tie is broken to starboard.
    assert np.mean(phi_m[:, 3] == expected[:, 3]) > 0.9


def test_build_shapes_and_mirror(dataset_dir):
    ds = logs.load_dataset(dataset_dir, progress=False)
    plain, meta = dm.build(ds, 7.0, 100, mirror=False, seed=0, progress=False)
    both, _ = dm.build(ds, 7.0, 100, mirror=True, seed=0, progress=False)
    # Two runs kept (8.5 and exactly 7); 150 samples -> 149 pairs -> 1 trajectory, 49 left.
    assert list(plain["run_ids"]) == ["run_001", "run_002"]
    assert plain["trajectories"].shape == (2, 100, 2) and plain["trajectories"].dtype == np.int64
    assert meta["remainder_samples"] == {"run_001": 49, "run_002": 49}
    assert meta["remainder_total"] == 98 and meta["n_samples"] == 298
    assert both["trajectories"].shape == (4, 100, 2)
    np.testing.assert_array_equal(both["trajectories"][:2], plain["trajectories"])
    np.testing.assert_array_equal(both["trajectories"][2:], dm.mirror_trajectories(plain["trajectories"]))
    np.testing.assert_array_equal(both["trajectory_mirrored"], [False, False, True, True])
    np.testing.assert_array_equal(both["trajectory_run"], [0, 1, 0, 1])
    # Trajectories are the first 100 (state, action) pairs of each run, in order.
    _, s, a = dm.run_samples(ds["run_002"])
    np.testing.assert_array_equal(plain["trajectories"][1], np.stack([s[:100], a[:100]], -1))
    assert plain["features"].shape == (298, 4)


def test_split_is_seeded_and_keeps_both_sides():
    a, b = dm.split_runs(10, seed=3), dm.split_runs(10, seed=3)
    np.testing.assert_array_equal(a, b)
    assert a.sum() == 2
    assert any((dm.split_runs(10, seed=s) != a).any() for s in range(4, 10))
    for n in (2, 3, 4):
        held = dm.split_runs(n, seed=0)
        assert 1 <= held.sum() <= n - 1
    assert dm.split_runs(1, seed=0).sum() == 0


def test_artifact_rebuilt_when_the_data_change(tmp_path, capsys):
    root = write_dataset(tmp_path / "school", {f"run_{i:03d}": (8.0, 8.0) for i in range(1, 6)})
    prof = config.profile("quick")
    out = tmp_path / "demos.npz"
    demos, record = dm.load_or_build(prof, dataset_dir=root, path=out)
    assert "building demos.npz" in capsys.readouterr().out
    assert record["params"]["threshold"] == 7.0 and record["params"]["mirror"] is True
    assert record["params"]["code"]["module"] == "shipstudy.demos.demonstrations"
    assert demos["trajectories"].shape == (10, 100, 2)
    assert demos["held_out"].sum() == 1  # 20 % of 5 runs
    dm.load_or_build(prof, dataset_dir=root, path=out)
    assert "building" not in capsys.readouterr().out  # fresh: reused
    pd.DataFrame([{"run_id": "run_005", "student_id": "S", "grade_teacher_1": 2.0,
                   "grade_teacher_2": 3.0}]).to_csv(root / "run_005" / "Log.csv", index=False)
    demos, _ = dm.load_or_build(prof, dataset_dir=root, path=out)
    assert "stale" in capsys.readouterr().out
    assert demos["trajectories"].shape == (8, 100, 2)


def test_expert_samples_and_selection(tmp_path):
    root = write_dataset(tmp_path / "school", {f"run_{i:03d}": (9.0, 8.0) for i in range(1, 6)})
    prof = config.profile("quick")
    kw = dict(dataset_dir=root, path=tmp_path / "demos.npz")
    phi, acts, ids = dm.expert_samples(prof, split="train", **kw)
    phi_h, _, ids_h = dm.expert_samples(prof, split="held_out", **kw)
    assert phi.shape == (4 * 149, 4) and acts.shape == ids.shape == (4 * 149,)
    assert phi_h.shape == (149, 4) and set(ids).isdisjoint(ids_h)
    phi2, acts2, _ = dm.expert_samples(prof, split="train", mirror=True, **kw)
    assert len(phi2) == 2 * len(phi)
    np.testing.assert_array_equal(acts2[len(acts):], 2 - acts)
    demos, _ = dm.load_or_build(prof, **kw)
    assert len(dm.select(demos, "train")) + len(dm.select(demos, "held_out")) == len(demos["trajectories"])
    assert len(dm.select(demos, "held_out")) == 2  # one run, its trajectory and its mirror
    table = analysis.split_table(demos)
    assert list(table["split"]).count("held_out") == 1 and table["trajectories"].sum() == 5
    with pytest.raises(ValueError, match="unknown split"):
        dm.select(demos, "test")


def test_pattern_table_hand_worked():
    s = [states.encode(15, 32, 150, -6),   # rudder starboard, destination starboard, safe port
         states.encode(-6, -12, 150, -15),  # all to port
         states.encode(0, 67, 3750, 0),     # rudder centred: not counted in the shares
         states.encode(27, -67, 3750, 6)]   # rudder starboard, destination port, safe starboard
    table = analysis.pattern_table(np.array(s)).set_index("pattern")
    assert table["value"].iloc[0] == pytest.approx(2 / 3) and table["samples"].iloc[0] == 3
    assert table["value"].iloc[1] == pytest.approx(2 / 3)
    assert table["value"].iloc[2] == pytest.approx((15 + 6) / 2)
    assert table["value"].iloc[3] == pytest.approx(27 / 2)


def test_run_metrics_with_a_given_reward(dataset_dir):
    ds = logs.load_dataset(dataset_dir, progress=False)
    metrics = analysis.run_metrics(ds, reward=lambda r, d, c, m: -np.abs(r), progress=False)
    for run in ds:
        row = metrics.set_index("run_id").loc[run.run_id]
        assert row["mean_reward"] == pytest.approx(-np.abs(run.own["rudder_deg"][:-1]).mean())
        gap = run.others_pos - run.own_pos[:, None]
        assert row["closest_m"] == pytest.approx(np.hypot(gap[..., 0], gap[..., 1]).min())
    table = analysis.compare_kept_rejected(metrics)
    assert list(table.index) == ["kept", "rejected"] and table.loc["kept", "runs"] == 2
    # Reusing the demonstrations' features gives the same table.
    demos, _ = dm.build(ds, 7.0, 100, mirror=False, seed=0, progress=False)
    again = analysis.run_metrics(ds, reward=lambda r, d, c, m: -np.abs(r), demos=demos, progress=False)
    pd.testing.assert_frame_equal(again, metrics)


def test_crossing_sample_meets_its_criteria(dataset_dir):
    run = logs.read_run(dataset_dir / "run_001")
    phi = dm.run_features(run, "thesis")  # the fixture's ships, without the channel's edge
    i = analysis.crossing_sample(run, phi)
    assert 60 <= i < run.n_samples  # the vessels of the fixture cross the own ship's course
    assert phi[i, 2] < analysis.DANGER_DCPA_M and phi[i, 3] != 0


# ----------------------------------------------------------------------------------------------
# The decision interval Δ


def straight_run(rudder_deg, run_id: str = "run_001", grade: float = 9.0) -> logs.Run:
    """A run alone at sea heading north at 5 m/s with a given rudder log: every feature but the
    rudder is fixed (destination ahead, D_CPA at its cap, max-D_CPA angle 0), so a sample's state
    is ``states.encode(rudder window value, 0, 3750, 0)``."""
    T = len(rudder_deg)
    own = pd.DataFrame({"time_s": np.arange(T, dtype=float), "x_m": 0.0, "y_m": 5.0 * np.arange(T),
                        "heading_deg": 0.0, "speed_ms": 5.0, "rudder_deg": np.asarray(rudder_deg, float)})
    log = {"run_id": run_id, "student_id": "S", "grade_teacher_1": grade, "grade_teacher_2": grade}
    return logs.Run(run_id, own, pd.DataFrame(), log, (), np.zeros((T, 0, 2)), np.zeros((T, 0)),
                    np.zeros((T, 0)))


# Window values as rudder angles, so each sample sits in a known window (index 0..6 = -27..27).
HAND_RUDDER = [0, 0, 6, 15, 15, 6, 0, -6, -15, -27, -27, -15, 0, 6]
HAND_WINDOW = [3, 3, 4, 5, 5, 4, 3, 2, 1, 0, 0, 1, 3, 4]
# Δ = 3: the action at t is the sign of window[t + 3] - window[t], + 1 (t = 0..10, 3 samples left out):
HAND_ACTIONS_3 = [2, 2, 1, 0, 0, 0, 0, 0, 1, 2, 2]


def test_actions_over_a_decision_interval():
    np.testing.assert_array_equal(states.feature_windows(np.array(HAND_RUDDER, float), 0, 0, 0)[:, 0],
                                  HAND_WINDOW)
    np.testing.assert_array_equal(dm.rudder_actions(HAND_RUDDER, delta=3), HAND_ACTIONS_3)
    # Δ = 1 is the step to the next sample, as before.
    np.testing.assert_array_equal(dm.rudder_actions(HAND_RUDDER, delta=1),
                                  [1, 2, 2, 1, 0, 0, 0, 0, 0, 1, 2, 2, 2])
    assert dm.rudder_actions([5.0, 6.0, 7.0], delta=3).shape == (0,)
    assert dm.rudder_actions([5.0], delta=3).shape == (0,)
    for bad in (0, -2, 2.5, True):
        with pytest.raises(ValueError, match="delta"):
            dm.rudder_actions(HAND_RUDDER, delta=bad)


def test_hand_built_run_read_every_three_seconds():
    run = straight_run(HAND_RUDDER)
    S = {r: states.encode(r, 0, 3750, 0) for r in (-27, -15, -6, 0, 6, 15, 27)}
    phi, s, a = dm.run_samples(run, delta=3, navigation="thesis")  # open water, as hand-worked
    np.testing.assert_array_equal(s, [S[r] for r in HAND_RUDDER[:11]])  # every 1-s sample but the last 3
    np.testing.assert_array_equal(a, HAND_ACTIONS_3)
    np.testing.assert_array_equal(phi[:, 0], HAND_RUDDER[:11])
    arrays, meta = dm.build(logs.Dataset(Path("hand"), [run]), 7.0, 2, mirror=True, seed=0,
                            progress=False, delta=3, navigation="thesis")
    # Phase 0 decides at samples 0, 3, 6, 9; phase 1 at 1, 4, 7, 10; phase 2 at 2, 5, 8: pieces of
    # 2 decisions give 2 + 2 + 1 trajectories and leave sample 8's decision over.
    expected = [[(S[0], 2), (S[15], 0)], [(S[0], 0), (S[-27], 2)],     # phase 0: samples 0, 3 | 6, 9
                [(S[0], 2), (S[15], 0)], [(S[-6], 0), (S[-27], 2)],    # phase 1: samples 1, 4 | 7, 10
                [(S[6], 1), (S[6], 0)]]                                # phase 2: samples 2, 5
    np.testing.assert_array_equal(arrays["trajectories"][:5], expected)
    np.testing.assert_array_equal(arrays["trajectory_start"], [0, 6, 1, 7, 2] * 2)
    np.testing.assert_array_equal(arrays["trajectory_phase"], [0, 0, 1, 1, 2] * 2)
    np.testing.assert_array_equal(arrays["trajectory_mirrored"], [False] * 5 + [True] * 5)
    np.testing.assert_array_equal(arrays["trajectories"][5:], dm.mirror_trajectories(np.array(expected)))
    assert meta["remainder_samples"] == {"run_001": 1} and meta["remainder_total"] == 1
    assert meta["no_action_samples"] == 3 and meta["n_samples"] == 11 and meta["delta"] == 3
    np.testing.assert_array_equal(arrays["actions"], HAND_ACTIONS_3)
    np.testing.assert_array_equal(arrays["sample_time"], np.arange(11.0))


def test_delta_one_gives_the_arrays_of_their_definition(dataset_dir):
    """Δ = 1 against the arrays written out from their definition: states of all samples but the
    last, actions the window step to the next sample, the pairs cut from the start of each run."""
    ds = logs.load_dataset(dataset_dir, progress=False)
    arrays, meta = dm.build(ds, 7.0, 40, mirror=False, seed=0, progress=False, delta=1)
    traj, start = [], []
    for run in (ds["run_001"], ds["run_002"]):
        full = states.encode_observation(dm.run_features(run))
        w = states.window_indices(full)[:, 0]
        pairs = np.stack([full[:-1], np.sign(np.diff(w)) + 1], -1)
        traj += [pairs[k * 40:(k + 1) * 40] for k in range(3)]  # 149 pairs: 3 of 40, 29 left
        start += [0, 40, 80]
    np.testing.assert_array_equal(arrays["trajectories"], traj)
    np.testing.assert_array_equal(arrays["trajectory_start"], start)
    assert not arrays["trajectory_phase"].any() and meta["remainder_total"] == 2 * 29
    default, _ = dm.build(ds, 7.0, 40, mirror=True, seed=0, progress=False)
    again, _ = dm.build(ds, 7.0, 40, mirror=True, seed=0, progress=False, delta=1)
    assert set(default) == set(again)
    for k in default:
        assert default[k].dtype == again[k].dtype and default[k].tobytes() == again[k].tobytes(), k


def test_phases_read_the_per_sample_pairs_every_delta(dataset_dir):
    ds = logs.load_dataset(dataset_dir, progress=False)
    arrays, meta = dm.build(ds, 7.0, 10, mirror=False, seed=0, progress=False, delta=5)
    # 150 samples -> 145 pairs with a 5-s action; each phase has 29 decisions: 2 trajectories, 9 left.
    assert arrays["trajectories"].shape == (2 * 10, 10, 2) and meta["n_samples"] == 2 * 145
    assert meta["remainder_samples"] == {"run_001": 45, "run_002": 45} and meta["no_action_samples"] == 10
    _, s, a = dm.run_samples(ds["run_002"], delta=5)
    for j in np.flatnonzero(arrays["trajectory_run"] == 1):
        first, p = arrays["trajectory_start"][j], arrays["trajectory_phase"][j]
        assert first % 5 == p
        idx = first + 5 * np.arange(10)
        np.testing.assert_array_equal(arrays["trajectories"][j], np.stack([s[idx], a[idx]], -1))
    rudder = ds["run_002"].own["rudder_deg"].to_numpy()
    np.testing.assert_array_equal(a, dm.rudder_actions(rudder, 5))


def test_artifact_names_and_params_record_delta(tmp_path):
    prof = config.profile("quick")
    assert dm.artifact_path(prof, 7.0, True).name == "demos-thr7-mirror.npz"
    assert dm.artifact_path(prof, 7.0, False, delta=5).name == "demos-thr7-plain-5s.npz"
    root = write_dataset(tmp_path / "school", {f"run_{i:03d}": (9.0, 8.0) for i in range(1, 6)}, n_samples=130)
    kw = dict(dataset_dir=root, path=tmp_path / "demos-3s.npz")
    demos, record = dm.load_or_build(prof, delta=3, **kw)
    assert record["params"]["delta"] == 3 and record["meta"]["no_action_samples"] == 15
    phi, acts, _ = dm.expert_samples(prof, split="all", delta=3, **kw)
    assert phi.shape == (5 * 127, 4)
    run = logs.read_run(root / "run_001")
    np.testing.assert_array_equal(acts[:127], dm.rudder_actions(run.own["rudder_deg"].to_numpy(), 3))
