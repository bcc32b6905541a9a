"""Tests of shipstudy.irl.objectworld (Levine et al. 2011) and of deep against linear MaxEnt IRL on it.

The generator is checked for determinism and by hand (dynamics, features, the reward's three
levels); the likelihood gradient the paper-method fits follow is checked against finite
differences on a windy world, where it differs from the visitation gap; and on a seeded 12 x 12
instance deep MaxEnt must recover a policy far better than linear MaxEnt, than its own fit by the
visitation gap, and than a reward of zero. Budgets are small and seeded.
"""

from __future__ import annotations

import numpy as np
import pytest

from shipstudy.irl import maxent as irl, objectworld as ow, problem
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
    # Measured: deep 0.20, linear 0.70, deep by the visitation gap 0.35, zero reward 8.1. Linear
    # MaxEnt can only make the reward rise or fall with each distance; the reward is a conjunction.
    assert evd_deep < 0.5 * evd_linear
    assert evd_deep < 0.75 * evd_gap
    assert evd_deep < 0.05 * evd_zero
