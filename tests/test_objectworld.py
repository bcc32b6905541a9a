"""Tests of shipstudy.irl.objectworld (Levine et al. 2011; the reviewer's generator of issue 28) and of
deep against linear MaxEnt IRL and a plain Algorithm 1 on them.

The generators are checked for determinism and by hand (dynamics, features, the reward's three
levels); the likelihood gradients the fits follow (finite horizon and stationary) are checked
against finite differences on a windy world, where they differ from the visitation gap; on a
seeded 12 x 12 instance deep MaxEnt must recover a policy far better than linear MaxEnt, than its
own fit by the visitation gap, and than a reward of zero; and on 10 instances of each generator the
study's deep fit must beat linear MaxEnt, the fit as it was before issue 28 and a plain NumPy
implementation of Wulfmeier et al.'s Algorithm 1 written for the tests (``tests/wulfmeier.py``).
Budgets are small (100 epochs) and seeded.
"""

from __future__ import annotations

import numpy as np
import pytest
import wulfmeier

from shipstudy.irl import maxent as irl, objectworld as ow, problem, stationary
from shipstudy.mdp import solvers as mdp

GAMMA = 0.9


def test_generator_is_deterministic_per_seed():
    a, b, c = (ow.make_objectworld(grid_size=8, n_objects=9, seed=s) for s in (3, 3, 4))
    for field in ("positions", "inner", "outer", "P", "reward", "features"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    assert not np.array_equal(a.positions, c.positions)
    assert len({tuple(p) for p in a.positions}) == 9  # distinct cells
    np.testing.assert_array_equal(ow.expert_demos(a, GAMMA, 5, 7, seed=1), ow.expert_demos(b, GAMMA, 5, 7, seed=1))
    assert not np.array_equal(ow.expert_demos(a, GAMMA, 5, 7, seed=1), ow.expert_demos(a, GAMMA, 5, 7, seed=2))


def test_transitions_are_stochastic_with_levines_wind():
    P = ow.transition_matrix(4, wind=0.3)
    assert P.shape == (16, 5, 16) and (P >= 0).all()
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    s = 1 * 4 + 1  # (row 1, col 1), inside: the five moves land on five different cells
    east, west, up, down = s + 1, s - 1, s - 4, s + 4
    np.testing.assert_allclose(P[s, 4, [east, s, up, down, west]], [0.7, 0.075, 0.075, 0.075, 0.075])
    # corner (0, 0): up and west stay in place, so "up" stays with 0.7 + 0.075 (west) + 0.075 (stay)
    np.testing.assert_allclose(P[0, 1, [0, 1, 4]], [0.85, 0.075, 0.075])
    np.testing.assert_array_equal(ow.transition_matrix(4, wind=0.0)[s].argmax(axis=1), [s, up, down, west, east])


def test_reward_and_features_by_hand():
    # 7 x 7: an object of outer colour 1 (index 0) at (3, 3) and one of outer colour 2 at (3, 5).
    pos, outer, inner = np.array([[3, 3], [3, 5]]), np.array([0, 1]), np.array([1, 1])
    reward = ow.levine_reward(7, pos, outer).reshape(7, 7)
    assert reward[3, 4] == 1.0  # 1 from colour 1 (< 3), 1 from colour 2 (< 2)
    assert reward[3, 1] == -1.0  # 2 from colour 1, 4 from colour 2
    assert reward[3, 6] == 0.0  # 3 from colour 1: "within 3" is strictly below 3
    assert reward[0, 0] == 0.0
    assert reward[4, 5] == 1.0  # sqrt(5) < 3 from colour 1, 1 from colour 2
    features = ow.distance_features(7, pos, inner, outer, 2).reshape(7, 7, 4)
    np.testing.assert_allclose(features[3, 4], [7 * np.sqrt(2), 1.0, 1.0, 1.0])  # no inner colour 0
    np.testing.assert_allclose(features[0, 0], [7 * np.sqrt(2), np.hypot(3, 3), np.hypot(3, 3), np.hypot(3, 5)])


def test_instance_has_three_levels_and_optimal_demos():
    world = ow.make_objectworld(seed=0)
    assert world.P.shape == (256, 5, 256) and world.features.shape == (256, 4)
    levels, counts = np.unique(world.reward, return_counts=True)
    np.testing.assert_array_equal(levels, [-1.0, 0.0, 1.0])
    assert counts.min() >= 20  # each level covers a good part of the grid
    demos = ow.expert_demos(world, GAMMA, n_trajectories=20, length=10, seed=0)
    policy = mdp.optimal_policy(world.P, world.reward, GAMMA)
    np.testing.assert_array_equal(demos[..., 1], policy[demos[..., 0]])
    assert len(np.unique(demos[:, 0, 0])) > 10  # start states spread over the grid
    assert ow.evd(world, world.reward, GAMMA) == pytest.approx(0.0, abs=1e-9)
    assert ow.evd(world, -world.reward, GAMMA) > ow.evd(world, np.zeros(256), GAMMA) > 1.0


def test_likelihood_gradient_is_the_finite_difference_gradient_on_a_windy_world():
    # On the windy grid the visitation gap is not the gradient of the demos' log-likelihood: the
    # states the wind took the demos to enter mu_demo as noise. Central differences, by hand.
    world = ow.make_objectworld(grid_size=3, n_objects=3, seed=0)
    rng = np.random.default_rng(0)
    demos = np.stack([rng.integers(9, size=(6, 5)), rng.integers(5, size=(6, 5))], axis=-1)
    r, h = rng.normal(size=9), 1e-6
    start = problem.start_distribution(demos, 9)

    def log_likelihood(reward):
        _, log_policy = mdp.maxent_forward_backward(world.P, reward, GAMMA, start, 5)
        return problem.demo_log_likelihood(log_policy, demos, 5)

    numeric = np.array([(log_likelihood(r + h * e) - log_likelihood(r - h * e)) / (2 * h) for e in np.eye(9)])
    np.testing.assert_allclose(irl.likelihood_gradient(world.P, r, GAMMA, demos), numeric, atol=1e-8)
    svf, _ = mdp.maxent_forward_backward(world.P, r, GAMMA, start, 5)
    gap = (problem.empirical_svf(demos, 9) - svf) / 5
    assert np.abs(gap - numeric).max() > 0.05


@pytest.fixture(scope="module")
def small_world():
    """12 x 12, 14 objects, 48 optimal demos of 24 steps: small enough to fit in about a second."""
    world = ow.make_objectworld(grid_size=12, n_objects=14, seed=0)
    return world, ow.expert_demos(world, GAMMA, n_trajectories=48, length=24, seed=0)


def test_deep_maxent_beats_linear_on_objectworld(small_world):
    world, demos = small_world
    deep = irl.deep_maxent_irl(world.features, world.P, demos, GAMMA, epochs=150, lr=0.01, seed=0)
    linear = irl.maxent_irl(world.features, world.P, demos, GAMMA, epochs=150, lr=0.05, seed=0)
    by_gap = irl.deep_maxent_irl(world.features, world.P, demos, GAMMA, epochs=150, lr=0.01, seed=0,
                                 objective="visitation")
    evd_deep, evd_linear, evd_gap = (ow.evd(world, r, GAMMA) for r in (deep, linear, by_gap))
    evd_zero = ow.evd(world, np.zeros(world.n_states), GAMMA)
    # Measured: deep 0.15 (0.20 on the raw features, before issue 28), linear 0.70, deep by the
    # visitation gap 0.61 (0.35 raw), zero reward 8.1. Linear MaxEnt can only make the reward rise
    # or fall with each distance; the reward is a conjunction.
    assert evd_deep < 0.5 * evd_linear
    assert evd_deep < 0.75 * evd_gap
    assert evd_deep < 0.05 * evd_zero


# ---------------------------------------------------------------------------------------------
# The reviewer's generator (issue 28)
# ---------------------------------------------------------------------------------------------


def test_reviewer_world_by_hand():
    P = ow.reviewer_transitions(4, wind=0.3)
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    s = 1 * 4 + 1  # (row 1, col 1): the five moves land on five cells
    stay, right, left, up, down = s, s + 1, s - 1, s - 4, s + 4
    np.testing.assert_allclose(P[s, 1, [right, stay, left, up, down]], [0.76, 0.06, 0.06, 0.06, 0.06])
    # corner (0, 0), "up": up and left stay in place, so staying has 0.7 + 3 x 0.06
    np.testing.assert_allclose(P[0, 3, [0, 1, 4]], [0.88, 0.06, 0.06])
    # 8 x 8: colour 0 at (2, 2), colour 1 at (2, 5); Chebyshev distances over 16
    pos, outer = np.array([[2, 2], [2, 5]]), np.array([0, 1])
    d = ow.chebyshev_distances(8, pos, outer).reshape(8, 8, 2)
    np.testing.assert_array_equal(d[5, 5], [3, 3])
    np.testing.assert_array_equal(d[0, 7], [5, 2])
    reward = ow.reviewer_reward(8, pos, outer).reshape(8, 8)
    assert reward[2, 4] == 1.0  # 2 from colour 0, 1 from colour 1
    assert reward[2, 0] == -1.0  # 2 from colour 0, 5 from colour 1
    assert reward[5, 5] == -1.0  # 3 from colour 0 ("within 3" includes 3), 3 from colour 1
    assert reward[6, 6] == 0.0  # 4 from colour 0


def test_reviewer_world_is_seeded_and_has_the_issues_shape():
    a, b, c = (ow.make_reviewer_world(seed=s) for s in (5, 5, 6))
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.reward, b.reward)
    assert not np.array_equal(a.positions, c.positions)
    assert a.P.shape == (256, 5, 256) and a.features.shape == (256, 2) and len(a.outer) == 25
    assert len({tuple(p) for p in a.positions}) == 25
    d = ow.chebyshev_distances(16, a.positions, a.outer)
    np.testing.assert_allclose(a.features, d / 16.0)
    np.testing.assert_array_equal(a.reward, ow.reviewer_reward(16, a.positions, a.outer))
    assert set(np.unique(a.reward)) == {-1.0, 0.0, 1.0}
    demos = ow.expert_demos(a, GAMMA, 64, 32, seed=0)
    np.testing.assert_array_equal(demos[..., 1], mdp.optimal_policy(a.P, a.reward, GAMMA)[demos[..., 0]])


def test_stationary_likelihood_gradient_is_the_finite_difference_gradient():
    world = ow.make_reviewer_world(grid_size=3, n_objects=3, seed=0)
    rng = np.random.default_rng(1)
    demos = np.stack([rng.integers(9, size=(6, 5)), rng.integers(5, size=(6, 5))], axis=-1)
    h = 1e-6
    for r in (rng.normal(size=9), rng.normal(size=(9, 5))):

        def log_likelihood(reward):
            v, q = mdp.soft_value_iteration(world.P, reward, GAMMA, tol=1e-13)
            return problem.demo_log_likelihood(q - v[:, None], demos, 5)

        numeric = np.zeros(r.shape)
        for idx in np.ndindex(*r.shape):
            e = np.zeros(r.shape)
            e[idx] = h
            numeric[idx] = (log_likelihood(r + e) - log_likelihood(r - e)) / (2 * h)
        got = stationary.stationary_likelihood_gradient(world.P, r, GAMMA, demos, tol=1e-13)
        np.testing.assert_allclose(got, numeric, atol=1e-8)


def _ten_fits(worlds, fits: tuple[str, ...], epochs: int = 100) -> dict[str, float]:
    """Mean EVD over the worlds of each of ``fits``: the study's deep fit (``deep``), the fit as it was
    before issue 28 (``before``), linear MaxEnt (``linear``), the NumPy Algorithm 1 (``reference``)."""
    make = {"deep": lambda w, d: irl.deep_maxent_irl(w.features, w.P, d, GAMMA, epochs=epochs, lr=0.01),
            "before": lambda w, d: irl.deep_maxent_irl(w.features, w.P, d, GAMMA, epochs=epochs, lr=0.01,
                                                       standardise=False),
            "linear": lambda w, d: irl.maxent_irl(w.features, w.P, d, GAMMA, epochs=epochs),
            "reference": lambda w, d: wulfmeier.fit(w.features, w.P, d, GAMMA, epochs=epochs)}
    return {name: float(np.mean([ow.evd(w, make[name](w, d), GAMMA) for w, d in worlds])) for name in fits}


def test_deep_fit_on_ten_reviewer_worlds_beats_linear_and_the_plain_algorithm():
    # Issue 28's generator at its size (16 x 16, 25 objects, 64 greedy demos of 32 steps), 100 epochs.
    # Measured: deep 0.074 (0.381 before issue 28), linear 0.487, the NumPy Algorithm 1 0.286.
    worlds = [(w, ow.expert_demos(w, GAMMA, 64, 32, seed=1000 + k))
              for k, w in enumerate(ow.make_reviewer_world(seed=k) for k in range(10))]
    evd = _ten_fits(worlds, ("deep", "linear", "reference"))
    assert evd["deep"] <= 0.25
    assert evd["deep"] <= 0.6 * evd["linear"]
    assert evd["deep"] <= evd["reference"]


def test_deep_fit_on_ten_levine_worlds_is_at_least_as_good_as_before_and_the_plain_algorithm():
    # The study's own objectworld, 12 x 12 with 14 objects and 48 demos of 24 steps, 100 epochs.
    # Measured: deep 0.168, before issue 28 0.208, the NumPy Algorithm 1 0.351 (linear MaxEnt 1.018).
    worlds = [(w, ow.expert_demos(w, GAMMA, 48, 24, seed=k))
              for k, w in enumerate(ow.make_objectworld(grid_size=12, n_objects=14, seed=k) for k in range(10))]
    evd = _ten_fits(worlds, ("deep", "before", "reference"))
    assert evd["deep"] <= evd["before"]
    assert evd["deep"] <= evd["reference"]
