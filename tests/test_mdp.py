"""Tests of shipstudy.mdp.solvers on MDPs small enough to solve by hand (thesis §2.4.3, §4.2.6).

Every expected number is worked out here, in closed form or by hand arithmetic, never by calling
the code under test; the sparse and dense paths are then checked against each other on a random MDP.
"""

from __future__ import annotations

import numpy as np
import pytest
import torch
from mdps import branch

from shipstudy.mdp import rollouts, solvers, transition_operator

LEFT, RIGHT = 0, 1
STAY, UP, DOWN, WEST, EAST = range(5)


def chain(n: int = 3) -> np.ndarray:
    """Deterministic chain of ``n`` states; action 0 steps left, 1 right; the ends are walls."""
    P = np.zeros((n, 2, n))
    for s in range(n):
        P[s, LEFT, max(s - 1, 0)] = 1.0
        P[s, RIGHT, min(s + 1, n - 1)] = 1.0
    return P


def grid(n: int) -> np.ndarray:
    """Deterministic ``n x n`` grid, state ``row * n + col``; stay/up/down/west/east, walls clip."""
    moves = {STAY: (0, 0), UP: (-1, 0), DOWN: (1, 0), WEST: (0, -1), EAST: (0, 1)}
    P = np.zeros((n * n, 5, n * n))
    for row in range(n):
        for col in range(n):
            for a, (dr, dc) in moves.items():
                r2, c2 = min(max(row + dr, 0), n - 1), min(max(col + dc, 0), n - 1)
                P[row * n + col, a, r2 * n + c2] = 1.0
    return P


def random_sparse_P(n_states: int, n_actions: int, nnz: int, seed: int) -> np.ndarray:
    """Random stochastic P with ``nnz`` nonzero successors per (s, a) row."""
    rng = np.random.default_rng(seed)
    P = np.zeros((n_states, n_actions, n_states))
    for s in range(n_states):
        for a in range(n_actions):
            P[s, a, rng.choice(n_states, nnz, replace=False)] = rng.random(nnz) + 0.1
    return P / P.sum(axis=2, keepdims=True)


# ---------------------------------------------------------------------------------------------
# Hard-max value iteration
# ---------------------------------------------------------------------------------------------


def test_value_iteration_on_chain_matches_hand_solution():
    # r = (0, 0, 1), gamma = 1/2. Best: walk right and stay. V2 = 1 + V2/2 -> 2; V1 = V2/2 = 1; V0 = 1/2.
    v, q = solvers.value_iteration(chain(), [0.0, 0.0, 1.0], 0.5)
    np.testing.assert_allclose(v, [0.5, 1.0, 2.0], atol=1e-9)
    # Q(s, a) = r(s) + V(next)/2.
    np.testing.assert_allclose(q, [[0.25, 0.5], [0.25, 1.0], [1.5, 2.0]], atol=1e-9)


def test_value_iteration_on_grid_matches_closed_form():
    # Reward 1 in the bottom-right corner only: V(s) = gamma^d(s) / (1 - gamma), d the Manhattan
    # distance to the corner (walk there, then stay).
    n, gamma = 4, 0.9
    reward = np.zeros(n * n)
    reward[-1] = 1.0
    rows, cols = np.divmod(np.arange(n * n), n)
    distance = (n - 1 - rows) + (n - 1 - cols)
    v, _ = solvers.value_iteration(grid(n), reward, gamma)
    np.testing.assert_allclose(v, gamma**distance / (1 - gamma), rtol=1e-9)


def test_optimal_policy_on_grid_walks_towards_the_goal():
    n = 4
    P, reward = grid(n), np.zeros(n * n)
    reward[-1] = 1.0
    policy = solvers.optimal_policy(P, reward, 0.9)
    rows, cols = np.divmod(np.arange(n * n), n)
    distance = (n - 1 - rows) + (n - 1 - cols)
    next_state = P[np.arange(n * n), policy].argmax(axis=1)
    assert policy[-1] == STAY
    np.testing.assert_array_equal(distance[next_state][:-1], distance[:-1] - 1)


def test_finite_horizon_value_iteration_on_chain():
    # gamma = 1, T = 3, r = (0, 0, 1): V[t](s) = the most reward collectable in the T - t steps left.
    # V[2] = r = (0, 0, 1); V[1] = r + max over neighbours of V[2] = (0, 1, 2); V[0] = (1, 2, 3).
    v, q = solvers.value_iteration(chain(), [0.0, 0.0, 1.0], 1.0, horizon=3)
    np.testing.assert_allclose(v, [[1, 2, 3], [0, 1, 2], [0, 0, 1]])
    np.testing.assert_allclose(q[2], [[0, 0], [0, 0], [1, 1]])  # last step: no future
    np.testing.assert_allclose(q[1, 1], [0 + 0, 0 + 1])  # state 1: left reaches V[2](0), right V[2](2)


# ---------------------------------------------------------------------------------------------
# Soft value iteration and the MaxEnt policy
# ---------------------------------------------------------------------------------------------


def test_soft_value_iteration_on_branch_matches_closed_form():
    # Absorbing state s with 2 self-loops: V = r + log(2 e^{gamma V}) -> V = (r + log 2) / (1 - gamma).
    # State 0: V0 = r0 + log(e^{gamma V1} + e^{gamma V2}), and the policy is the softmax of gamma V.
    gamma, r = 0.8, np.array([0.3, 1.0, -1.0])
    v1, v2 = (r[1] + np.log(2)) / (1 - gamma), (r[2] + np.log(2)) / (1 - gamma)
    v0 = r[0] + np.log(np.exp(gamma * v1) + np.exp(gamma * v2))
    v, q = solvers.soft_value_iteration(branch(), r, gamma)
    np.testing.assert_allclose(v, [v0, v1, v2], rtol=1e-9)
    np.testing.assert_allclose(q[0], [r[0] + gamma * v1, r[0] + gamma * v2], rtol=1e-9)
    p_to_1 = 1.0 / (1.0 + np.exp(gamma * (v2 - v1)))
    np.testing.assert_allclose(solvers.maxent_policy(q)[0], [p_to_1, 1 - p_to_1], rtol=1e-9)
    np.testing.assert_allclose(solvers.maxent_policy(q)[1:], 0.5)  # both actions of a sink are equal


def test_finite_horizon_soft_values_on_branch_match_geometric_sum():
    # A sink with k steps left: V = (r + log 2)(1 + gamma + ... + gamma^{k-1}).
    gamma, T, r = 0.7, 5, np.array([0.0, 2.0, 0.5])
    v, _ = solvers.soft_value_iteration(branch(), r, gamma, horizon=T)
    for t in range(T):
        steps_left = T - t
        geometric = (1 - gamma**steps_left) / (1 - gamma)
        np.testing.assert_allclose(v[t, 1:], (r[1:] + np.log(2)) * geometric, rtol=1e-12)


def test_soft_value_iteration_is_stable_for_huge_rewards():
    # exp(gamma V1) would overflow; the answer, written stably by hand, is
    # V0 = gamma V1 + log(1 + e^{gamma (V2 - V1)}).
    gamma, r = 0.9, np.array([0.0, 1000.0, 990.0])
    v1, v2 = (r[1] + np.log(2)) / (1 - gamma), (r[2] + np.log(2)) / (1 - gamma)
    v, q = solvers.soft_value_iteration(branch(), r, gamma)
    np.testing.assert_allclose(v, [gamma * v1 + np.log1p(np.exp(gamma * (v2 - v1))), v1, v2], rtol=1e-9)
    policy = solvers.maxent_policy(q)
    assert np.isfinite(policy).all()
    np.testing.assert_allclose(policy[0, 1], np.exp(gamma * (v2 - v1)), rtol=1e-6)


def test_soft_value_iteration_with_a_vanishing_alternative():
    # V2 - V1 = -20000: e^{gamma (V2 - V1)} is 0 in floating point, so V0 = gamma V1 exactly and the
    # losing action's probability is below 1e-40 (the solver floors exponents at -100).
    gamma, r = 0.9, np.array([0.0, 1000.0, -1000.0])
    v1, v2 = (r[1] + np.log(2)) / (1 - gamma), (r[2] + np.log(2)) / (1 - gamma)
    v, q = solvers.soft_value_iteration(branch(), r, gamma)
    np.testing.assert_allclose(v, [gamma * v1, v1, v2], rtol=1e-9)
    svf, log_policy = solvers.maxent_forward_backward(branch(), r, gamma, 0, 5)
    np.testing.assert_allclose(svf, [1.0, 4.0, 0.0], atol=1e-40)
    assert log_policy[0, 0, 1] < -1000


def test_soft_values_lie_between_hard_values_and_hard_plus_entropy_bound():
    # max_a Q <= log sum_a exp Q <= max_a Q + log A, so V_hard <= V_soft <= V_hard + log A / (1 - gamma).
    P, gamma = random_sparse_P(30, 3, 5, seed=1), 0.9
    reward = np.random.default_rng(2).normal(size=30)
    v_hard, _ = solvers.value_iteration(P, reward, gamma)
    v_soft, _ = solvers.soft_value_iteration(P, reward, gamma)
    assert (v_soft >= v_hard - 1e-9).all()
    assert (v_soft <= v_hard + np.log(3) / (1 - gamma) + 1e-9).all()


# ---------------------------------------------------------------------------------------------
# Visitation frequencies
# ---------------------------------------------------------------------------------------------


def test_expected_svf_on_branch():
    # From state 0 with policy (p, 1 - p): D_0 = (1, 0, 0), then (0, p, 1 - p) for every later step.
    p, T = 0.3, 6
    policy = np.array([[p, 1 - p], [0.5, 0.5], [0.5, 0.5]])
    svf = solvers.expected_svf(branch(), policy, 0, T)
    np.testing.assert_allclose(svf, [1.0, (T - 1) * p, (T - 1) * (1 - p)], atol=1e-12)


def test_expected_svf_of_a_two_state_switch_matches_closed_form():
    # Action 0 stays, action 1 switches; switching with probability q gives P(in state 0 at t)
    # = 1/2 + (1 - 2q)^t / 2 from state 0, so the visits to 0 in T steps are
    # T/2 + (1 - (1 - 2q)^T) / (4q).
    P = np.zeros((2, 2, 2))
    P[0, 0, 0] = P[1, 0, 1] = P[0, 1, 1] = P[1, 1, 0] = 1.0
    q, T = 0.2, 7
    svf = solvers.expected_svf(P, np.array([[1 - q, q], [1 - q, q]]), [1.0, 0.0], T)
    visits_0 = T / 2 + (1 - (1 - 2 * q) ** T) / (4 * q)
    np.testing.assert_allclose(svf, [visits_0, T - visits_0], rtol=1e-12)


def test_expected_svf_with_time_varying_policy_on_chain():
    # Right at t = 0 and 1, left at t = 2, starting half in 0 and half in 2. From 0 the visits are
    # 0, 1, 2; from 2 (right hits the wall) 2, 2, 2. The last step's policy is never used: no step follows it.
    right, left = np.eye(2)[[RIGHT] * 3], np.eye(2)[[LEFT] * 3]
    policy = np.stack([right, right, left])  # (T, n_states, n_actions)
    svf = solvers.expected_svf(chain(), policy, [0.5, 0.0, 0.5], 3)
    np.testing.assert_allclose(svf, [0.5 * 1, 0.5 * 1, 0.5 * 1 + 0.5 * 3])
    # A deterministic stationary policy given as actions per state: always right from 0.
    np.testing.assert_allclose(solvers.expected_svf(chain(), np.array([RIGHT] * 3), 0, 4), [1, 1, 2])


def test_maxent_forward_backward_on_branch():
    # The only choice is at t = 0 in state 0; the sinks then have T - 1 steps left, so the policy
    # there is the softmax of gamma (r_s + log 2)(1 - gamma^{T-1}) / (1 - gamma) over s = 1, 2.
    gamma, T, r = 0.9, 4, np.array([0.0, 1.0, 0.0])
    later = (r[1:] + np.log(2)) * (1 - gamma ** (T - 1)) / (1 - gamma)
    p_to_1 = 1.0 / (1.0 + np.exp(gamma * (later[1] - later[0])))
    svf, log_policy = solvers.maxent_forward_backward(branch(), r, gamma, 0, T)
    np.testing.assert_allclose(svf, [1.0, (T - 1) * p_to_1, (T - 1) * (1 - p_to_1)], rtol=1e-12)
    np.testing.assert_allclose(np.exp(log_policy[0, 0]), [p_to_1, 1 - p_to_1], rtol=1e-12)
    assert log_policy.shape == (T, 3, 2)
    np.testing.assert_allclose(np.exp(log_policy).sum(axis=2), 1.0)


# ---------------------------------------------------------------------------------------------
# Policy values and the expected value difference
# ---------------------------------------------------------------------------------------------


def test_policy_value_on_chain():
    # Always left from r = (0, 0, 1): V0 = 0 forever; V1 = 0 + gamma V0 = 0; V2 = 1 + gamma V1 = 1.
    # The 50/50 policy, gamma = 1/2: V0 = V0/4 + V1/4, V1 = V0/4 + V2/4, V2 = 1 + V1/4 + V2/4,
    # so V1 = 3 V0, V2 = 11 V0 and 33 V0 / 4 = 1 + 3 V0 / 4, i.e. V0 = 2/15.
    v = solvers.policy_value(chain(), np.array([LEFT] * 3), [0.0, 0.0, 1.0], 0.5)
    np.testing.assert_allclose(v, [0.0, 0.0, 1.0], atol=1e-9)
    v = solvers.policy_value(chain(), np.full((3, 2), 0.5), [0.0, 0.0, 1.0], 0.5)
    np.testing.assert_allclose(v, [2 / 15, 6 / 15, 22 / 15], atol=1e-9)


def test_expected_value_difference_on_branch():
    # True reward in state 1, learned reward in state 2. From 0, the true optimum goes to 1:
    # V*(0) = 0 + gamma / (1 - gamma); the learned policy goes to 2, worth 0. Sinks lose nothing.
    gamma, true, learned = 0.75, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]
    loss_at_0 = gamma / (1 - gamma)
    assert solvers.expected_value_difference(branch(), true, learned, gamma, start=0) == pytest.approx(loss_at_0)
    assert solvers.expected_value_difference(branch(), true, learned, gamma) == pytest.approx(loss_at_0 / 3)
    assert solvers.expected_value_difference(branch(), true, true, gamma) == pytest.approx(0.0, abs=1e-9)


# ---------------------------------------------------------------------------------------------
# The operator: sparse and dense paths
# ---------------------------------------------------------------------------------------------


def test_operator_round_trips_P_and_chooses_its_path_by_size_and_density():
    small = chain()
    np.testing.assert_array_equal(transition_operator.as_operator(small).to_numpy(), small)
    assert not transition_operator.as_operator(small).sparse  # 18 entries: too small for the sparse path
    large = random_sparse_P(300, 3, 10, seed=0)  # 270 000 entries, 3 % nonzero
    op = transition_operator.as_operator(large)
    assert op.sparse
    np.testing.assert_allclose(op.to_numpy(), large, rtol=1e-15)
    assert transition_operator.as_operator(op) is op  # a prepared operator is reused, not rebuilt


def test_as_operator_rejects_non_stochastic_P():
    P = chain()
    P[1, 0, 0] = 0.5  # row (1, left) now sums to 0.5
    with pytest.raises(ValueError, match="sum to 1"):
        transition_operator.as_operator(P)
    with pytest.raises(ValueError, match="shape"):
        transition_operator.as_operator(np.ones((3, 2, 4)) / 4)


@pytest.fixture(scope="module")
def both_paths():
    P = random_sparse_P(80, 3, 20, seed=3)
    return P, transition_operator.as_operator(P, sparse=False), transition_operator.as_operator(P, sparse=True)


def test_sparse_and_dense_paths_agree(both_paths):
    P, dense, sparse = both_paths
    assert sparse.sparse and not dense.sparse
    rng = np.random.default_rng(4)
    reward, start = rng.normal(size=80), rng.dirichlet(np.ones(80))
    for solve in (solvers.value_iteration, solvers.soft_value_iteration):
        for horizon in (None, 12):
            for a, b in zip(solve(dense, reward, 0.9, horizon=horizon), solve(sparse, reward, 0.9, horizon=horizon)):
                np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-10)
    policy = rng.dirichlet(np.ones(3), size=80)
    np.testing.assert_allclose(solvers.expected_svf(dense, policy, start, 30),
                               solvers.expected_svf(sparse, policy, start, 30))
    for a, b in zip(solvers.maxent_forward_backward(dense, reward, 0.95, start, 25),
                    solvers.maxent_forward_backward(sparse, reward, 0.95, start, 25)):
        np.testing.assert_allclose(a, b, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(solvers.policy_value(dense, policy, reward, 0.9),
                               solvers.policy_value(sparse, policy, reward, 0.9))
    other = rng.normal(size=80)
    assert solvers.expected_value_difference(dense, reward, other, 0.9) == pytest.approx(
        solvers.expected_value_difference(sparse, reward, other, 0.9))


def test_maxent_log_policy_fills_reused_buffers_as_a_fresh_solve(both_paths):
    # A fit hands the same (V, Q) buffers to every epoch: nothing of the previous reward may remain.
    P, dense, sparse = both_paths
    rng = np.random.default_rng(6)
    buffers = (torch.full((12, 80), np.nan, dtype=torch.float64), torch.full((12, 3, 80), np.nan, dtype=torch.float64))
    for op in (dense, sparse):
        for reward in (rng.normal(size=80), 50.0 * rng.normal(size=(80, 3)), rng.normal(size=80)):
            _, expected = solvers.maxent_forward_backward(op, reward, 0.9, 0, 12)
            got = solvers.maxent_log_policy(op, torch.from_numpy(np.ascontiguousarray(reward.T)), 0.9, 12, out=buffers)
            assert got.data_ptr() == buffers[1].data_ptr()
            np.testing.assert_array_equal(got.transpose(1, 2).numpy(), expected)
            np.testing.assert_allclose(np.exp(expected).sum(axis=2), 1.0, rtol=1e-12)


def test_operator_products_match_a_loop_over_states_and_actions(both_paths):
    # The readable reference: E[v(s') | s, a] and sum_{s,a} w[s, a] P[s, a, s'] by explicit loops.
    P, dense, sparse = both_paths
    rng = np.random.default_rng(5)
    v, w = rng.normal(size=80), rng.random((80, 3))
    expect = np.array([[P[s, a] @ v for s in range(80)] for a in range(3)])
    push = sum(w[s, a] * P[s, a] for s in range(80) for a in range(3))
    for op in (dense, sparse):
        np.testing.assert_allclose(op.expect(torch.from_numpy(v)).numpy(), expect, rtol=1e-12)
        np.testing.assert_allclose(op.push(torch.from_numpy(w.T.copy())).numpy(), push, rtol=1e-12)


# ---------------------------------------------------------------------------------------------
# Rewards per state and action
# ---------------------------------------------------------------------------------------------


def test_state_action_reward_on_branch_matches_hand_solution():
    """On the branch, a cost on action 1 in state 0 outweighs the better state it leads to."""
    P = branch()
    r_state = np.array([0.0, 0.0, 1.0])  # state 2 is better by 1 per step
    r_sa = np.repeat(r_state[:, None], 2, axis=1)
    r_sa[0, 1] -= 20.0  # reaching state 2 costs 20 once
    gamma = 0.9
    v, q = solvers.value_iteration(P, r_sa, gamma)
    # Q(0, 0) = 0 + 0.9 * 0; Q(0, 1) = -20 + 0.9 * (1 / 0.1) = -11.
    assert q[0, 0] == pytest.approx(0.0, abs=1e-9)
    assert q[0, 1] == pytest.approx(-20.0 + 0.9 * 10.0, abs=1e-7)
    assert solvers.optimal_policy(P, r_sa, gamma)[0] == 0
    assert solvers.optimal_policy(P, r_state, gamma)[0] == 1
    # A state reward given as (n_states, n_actions) with equal columns is the same problem.
    same = np.repeat(r_state[:, None], 2, axis=1)
    np.testing.assert_allclose(solvers.value_iteration(P, same, gamma)[0],
                               solvers.value_iteration(P, r_state, gamma)[0])
    np.testing.assert_allclose(solvers.policy_value(P, 0 * solvers.optimal_policy(P, r_sa, gamma), r_sa, gamma)[0], 0.0,
                               atol=1e-9)
    np.testing.assert_allclose(solvers.policy_value(P, np.array([1, 0, 0]), r_sa, gamma)[0], -11.0, atol=1e-7)


def test_state_action_visits_sum_to_the_state_visits_and_match_the_policy():
    P = random_sparse_P(6, 3, 4, seed=2)
    rng = np.random.default_rng(0)
    r_sa = rng.normal(size=(6, 3))
    start = np.full(6, 1 / 6)
    svf, log_pi = solvers.maxent_forward_backward(P, r_sa, 0.9, start, 7)
    svf_sa, log_pi2 = solvers.maxent_forward_backward(P, r_sa, 0.9, start, 7, state_action=True)
    np.testing.assert_allclose(log_pi, log_pi2)
    assert svf_sa.shape == (6, 3)
    np.testing.assert_allclose(svf_sa.sum(axis=1), svf, atol=1e-12)
    assert svf_sa.sum() == pytest.approx(7.0)
    # By hand: D_0 = start, D_{t+1}(s') = sum D_t(s) pi_t(a|s) P[s, a, s'], visits sum D_t(s) pi_t(a|s).
    pi, d, want = np.exp(log_pi), start.copy(), np.zeros((6, 3))
    for t in range(7):
        want += d[:, None] * pi[t]
        d = np.einsum("s,sa,sap->p", d, pi[t], P)
    np.testing.assert_allclose(svf_sa, want, atol=1e-12)
    with pytest.raises(ValueError, match="reward must have shape"):
        solvers.value_iteration(P, np.zeros((6, 2)), 0.9)


def test_sample_trajectories_follows_a_deterministic_chain_and_the_policy_frequencies():
    P = branch()
    policy = np.zeros((3, 3, 2))
    policy[:, :, 1] = 1.0  # always action 1: 0 -> 2, then 2 stays
    out = rollouts.sample_trajectories(P, policy, np.array([0, 1]), np.random.default_rng(0))
    np.testing.assert_array_equal(out[0], [[0, 1], [2, 1], [2, 1]])
    np.testing.assert_array_equal(out[1, :, 0], [1, 1, 1])
    policy = np.full((1, 3, 2), 0.5)
    policy[0, 0] = [0.25, 0.75]
    out = rollouts.sample_trajectories(P, policy, np.zeros(20_000, int), np.random.default_rng(1))
    assert out[:, 0, 1].mean() == pytest.approx(0.75, abs=0.01)
