"""Simulated manoeuvres: restored situations, candidate plans, their features, and the trajectory fit's round trip."""

from __future__ import annotations

import numpy as np
import pytest

from shipstudy import config, school, states
from shipstudy.agents import planner, training_situations
from shipstudy.demos import grading, logs
from shipstudy.irl import epic, trajectory
from shipstudy.irl.feature_reward import FeatureReward
from shipstudy.manoeuvres import basis, decisions, library as lib, rollout
from shipstudy.school import writer
from shipstudy.sim import dynamics, world as W, world_compiled
from shipstudy.sim.dynamics import nomoto_step


@pytest.fixture(scope="module")
def quick_run() -> logs.Run:
    prof = config.profile("quick")
    dataset = logs.load_dataset(school.ensure_dataset(prof), progress=False)
    return dataset[grading.kept_run_ids(dataset, prof.grade_threshold)[0]]


def test_the_yaw_rate_is_recovered_from_headings_under_the_nomoto_model():
    rng = np.random.default_rng(3)
    rudder = np.repeat(rng.choice([-15.0, 0.0, 8.0, 25.0], 40), 10)  # row t: held over t-1 -> t
    heading, yaw = np.zeros(len(rudder)), np.zeros(len(rudder))
    yaw[0] = 0.4
    for t in range(1, len(rudder)):
        heading[t], yaw[t] = nomoto_step(heading[t - 1], yaw[t - 1], rudder[t])
    logged = np.round(np.mod(heading, 360.0), 2)  # the logs' rounding
    est = decisions.yaw_rates(logged, rudder)
    assert np.isnan(est[: decisions.YAW_WINDOW_S]).all()
    assert np.nanmax(np.abs(est - yaw)) < 0.01  # deg/s; rates reach 1.25 deg/s


def test_the_logged_rudder_replayed_from_a_restored_decision_sails_the_logged_track(quick_run):
    d = decisions.run_decisions(quick_run, 120, 5, "channel")
    assert d.n_decisions > 100
    worst = 0.0
    for i in range(0, d.n_decisions, 7):
        t = int(d.time[i])
        sailed = rollout.replay_logged(d, i, 120)
        worst = max(worst, np.hypot(*(sailed[:, :2] - quick_run.own_pos[t + 1: t + 121]).T).max())
        gap = np.abs((sailed[:, 2] - quick_run.own["heading_deg"].to_numpy()[t + 1: t + 121] + 180) % 360 - 180)
        assert gap.max() < 0.1  # deg
    assert worst < 1.0  # m, after two minutes


def test_manoeuvres_reach_every_window_and_come_back():
    plans = lib.manoeuvres(np.array([3, 0]), 24, holds_s=(20,), delta=5)
    w = lib.windows_of(plans, np.array([3, 0]))
    assert plans.shape == (2, 14, 24)
    for k in range(14):
        target = k // 2
        assert w[0, k].min() <= target <= w[0, k].max()
    assert (w[:, ::2, -1] == lib.MIDSHIPS).all()  # held 20 s, then back to midships
    assert (w[0, 1::2, -1] == np.arange(7)).all()  # held the whole horizon


def test_the_library_holds_the_demonstration_first_and_masks_its_copies():
    library = lib.Library("wide", 60)
    demo = np.ones((1, 12), np.int8)  # keep throughout, from midships
    plans = library.plans(demo, np.array([lib.MIDSHIPS]))
    assert plans.shape == (1, library.n_plans, 12) and (plans[0, 0] == 1).all()
    keep = lib.distinct(plans, np.array([lib.MIDSHIPS]))
    assert keep[0, 0]
    # the manoeuvre "to midships, held" is the demonstration again
    copies = [k for k in range(library.n_plans) if not keep[0, k]]
    assert copies and all((lib.windows_of(plans, np.array([3]))[0, k] == 3).all() for k in copies)


def test_rollout_features_are_those_of_the_environment_step_by_step(quick_run):
    d = decisions.run_decisions(quick_run, 60, 5, "channel")
    i = d.n_decisions // 2
    plans = lib.manoeuvres(d.rudder_window[i: i + 1], 12, (20,), 5)[:, [2, 12]]
    one = decisions.RunDecisions(**{**d.__dict__, "time": d.time[i: i + 1], "own": d.own[i: i + 1],
                                    "rudder": d.rudder[i: i + 1], "active": d.active[i: i + 1],
                                    "actions": d.actions[i: i + 1]})
    features, closest = rollout.rollout(one, plans)
    # the same plan stepped by the compiled world, the vessels put where the log has them
    t0 = int(one.time[0])
    for p in range(plans.shape[1]):
        world = W.make_world(one.own[0, :2], one.own[0, 2], one.own[0, 4], one.waypoints[-1],
                             others_pos=one.others_pos[t0], valid=np.ones(one.others_pos.shape[1], bool),
                             own_rudder=one.rudder[0], own_yaw_rate=one.own[0, 3], route=one.waypoints[1:])
        world.active[:] = one.active[0]
        world.destination[:] = one.waypoints[one.active[0]]
        channels = world_compiled.Channels(1)
        channels.set(0, one.channel)
        w = one.rudder_window[0]
        for t in range(60):
            if t % 5 == 0:
                w = min(max(w + plans[0, p, t // 5] - 1, 0), 6)
            world = world_compiled.step(world, states.RUDDER_VALUES[w])
            world.others_pos[0] = one.others_pos[t0 + t + 1]
            speed = np.hypot(*one.others_vel[t0 + t + 1].T)
            world.others_heading[0] = np.degrees(np.arctan2(*one.others_vel[t0 + t + 1].T)) % 360
            world.others_speed[0] = speed
            if (t + 1) % 5 == 0:
                obs, _, near = world_compiled.observe_events(world, channels, True)
                np.testing.assert_allclose(features[0, p, (t + 1) // 5 - 1], obs[0], rtol=0, atol=0.05)
    assert closest.shape == (1, 2) and np.all(closest > 0)


def test_epic_ignores_shaping_and_scale_and_sees_a_different_reward():
    rng = np.random.default_rng(0)
    phi = np.column_stack([rng.choice(states.RUDDER_VALUES, 400), rng.uniform(-90, 90, 400),
                           rng.uniform(0, 4200, 400), rng.choice(states.MAX_DCPA_ANGLE_VALUES, 400)])
    nxt, act, gamma = np.roll(phi, 1, axis=0), rng.integers(0, 3, 400), 0.9
    base = epic.state_action(lambda p: -np.exp(-(p[:, 2] / 400) ** 2) - 0.01 * np.abs(p[:, 1]), move=-0.1)

    def shaped(p, a, q):  # scaled, shifted and shaped by a potential of D_CPA
        return 5.0 * base(p, a, q) + 2.0 + gamma * 0.003 * q[:, 2] - 0.003 * p[:, 2]

    assert epic.epic(base, shaped, phi, act, nxt, gamma) < 1e-6
    assert np.corrcoef(base(phi, act, nxt), shaped(phi, act, nxt))[0, 1] < 0.9  # Pearson alone is fooled
    other = epic.state_action(lambda p: -np.abs(p[:, 0]))
    assert epic.epic(base, other, phi, act, nxt, gamma) > 0.3


def test_the_expectation_of_a_reward_that_ignores_the_next_state_is_the_sampled_one():
    rng = np.random.default_rng(1)
    phi = np.column_stack([rng.choice(states.RUDDER_VALUES, 300), rng.uniform(-90, 90, 300),
                           rng.uniform(0, 4200, 300), rng.choice(states.MAX_DCPA_ANGLE_VALUES, 300)])
    nxt, act = np.roll(phi, 3, axis=0), rng.integers(0, 3, 300)
    reward = epic.state_action(lambda p: -np.exp(-(p[:, 2] / 700) ** 2) + 0.002 * p[:, 0], move=-0.3, seconds=5)
    sampled = lambda p, a, q: reward(p, a, q)  # noqa: E731 -- the same reward, seen as any R(s, a, s')
    fast, slow = (epic.canonical(r, phi, act, nxt, 0.97) for r in (reward, sampled))
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-12)
    assert np.ptp(fast) > 0.1
    np.testing.assert_allclose(reward.mean_over_actions(phi), np.mean([reward(phi, np.full(300, a), nxt)
                                                                        for a in range(states.N_ACTIONS)], axis=0))


# --- the round trip: a planner's demonstrations, recovered ------------------------------------

TEST_THETA = np.zeros(basis.N_TERMS)
"""The test's own reward (not the school's intent): danger below a kilometre, the destination
ahead, small rudder, few moves, evasion towards the max-D_CPA angle."""
TEST_THETA[[0, 1, 2, 3]] = [-3.0, -2.5, -1.0, -0.2]
TEST_THETA[[8, 9, 10, 11, 12]] = [-0.05, -0.3, -1.0, -2.0, -3.0]
TEST_THETA[13] = -0.5
TEST_THETA[[15, 16, 17]] = [0.6, 0.5, 0.1]
TEST_THETA[-1] = -0.4


def _sail(reward: FeatureReward, rng: np.random.Generator, n_vessels: int) -> dict[str, np.ndarray]:
    """One random encounter sailed by the Boltzmann planner on ``reward``; its log as arrays."""
    sc = training_situations.encounter(rng, n_vessels)
    world = W.make_world(sc.agent.position, sc.agent.heading, sc.agent.speed, sc.agent.destination,
                         others_pos=np.array([v.position for v in sc.vessels]),
                         others_heading=[v.heading for v in sc.vessels], others_speed=[v.speed for v in sc.vessels])
    rows = {"pos": [world.own_pos[0]], "heading": [world.own_heading[0]], "rudder": [0.0],
            "others": [world.others_pos[0].copy()], "others_heading": [world.others_heading[0].copy()]}
    window = lib.MIDSHIPS
    for t in range(min(sc.max_steps, 900)):
        if t % 5 == 0:
            a = planner.plan_action(reward, world, 0, None, 60, 5, temperature=0.3, rng=rng)
            window = min(max(window + a - 1, 0), 6)
        world = world_compiled.step(world, states.RUDDER_VALUES[window])
        for k, v in (("pos", world.own_pos[0]), ("heading", world.own_heading[0]), ("rudder", world.own_rudder[0]),
                     ("others", world.others_pos[0].copy()), ("others_heading", world.others_heading[0].copy())):
            rows[k].append(v)
        if W.arrived(world)[0]:
            break
    return {k: np.array(v) for k, v in rows.items()}


def test_a_planners_demonstrations_give_back_its_reward(tmp_path):
    reward = FeatureReward(theta=TEST_THETA)
    rng = np.random.default_rng(11)
    phi, masks = [], []
    library = lib.Library("wide", 60)
    for k in range(10):
        log = _sail(reward, rng, 1 + k % 2)
        folder = tmp_path / f"run_{k:03d}"
        folder.mkdir()
        writer.write_dynamics(folder / "ShipDynamics.csv", log["pos"], log["heading"], log["rudder"])
        ids = [f"T{j + 1:02d}" for j in range(log["others"].shape[1])]
        writer.write_traffic(folder / "Traffic.csv", log["others"], log["others_heading"], ids)
        writer.write_log(folder / "Log.csv", folder.name, "S001", np.array([8.0, 8.0]))
        run = logs.read_run(folder)
        d = decisions.run_decisions(run, library.horizon_s, library.delta, "thesis", stride_s=10)
        plans = library.plans(d.actions, d.rudder_window)
        features, _ = rollout.rollout(d, plans)
        phi.append(basis.discounted_sums(features.astype(float), lib.moves(plans, d.rudder_window), 0.995, 5, 5))
        masks.append(lib.distinct(plans, d.rudder_window))
    theta = trajectory.fit_linear(np.concatenate(phi), np.concatenate(masks))
    learned, truth = FeatureReward(theta=theta).state_table(), reward.state_table()
    assert np.corrcoef(learned, truth)[0, 1] >= 0.9


def test_the_planner_turns_away_from_a_ship_it_would_hit():
    reward = FeatureReward(theta=TEST_THETA)
    # head-on: a ship 3 km ahead on a reciprocal course
    world = W.make_world([0.0, 0.0], 0.0, dynamics.OWN_SPEED, [0.0, 6000.0], others_pos=[[0.0, 3000.0]],
                         others_heading=[180.0], others_speed=[6.0])
    near, window = np.inf, lib.MIDSHIPS
    for t in range(600):
        if t % 5 == 0:
            window = min(max(window + planner.plan_action(reward, world, 0) - 1, 0), 6)
        world = world_compiled.step(world, states.RUDDER_VALUES[window])
        near = min(near, float(W.closest_distance(world)[0]))
    assert near > dynamics.COLLISION_DISTANCE * 2
