"""Tests of shipstudy.irl (maxent, alger, problem, metrics) against MDPs whose reward is known (§2.4.3, §4.2.6).

The metrics and the Theano-library variant's update rules are checked against hand arithmetic;
the fits are checked by what they recover: a linear reward by linear MaxEnt, a reward no linear
model can express by deep MaxEnt (and not by linear MaxEnt). Budgets are tiny and seeded.
"""

from __future__ import annotations

import numpy as np
import pytest
import torch
from mdps import branch

from shipstudy.irl import alger, forms, maxent as irl, metrics, problem
from shipstudy.mdp import solvers as mdp, transition_operator

STAY, UP, DOWN, WEST, EAST = range(5)


def slippery_grid(n: int, slip: float = 0.2) -> np.ndarray:
    """``n x n`` grid, state ``row * n + col``; each move succeeds with ``1 - slip``, else the ship stays."""
    moves = {STAY: (0, 0), UP: (-1, 0), DOWN: (1, 0), WEST: (0, -1), EAST: (0, 1)}
    P = np.zeros((n * n, 5, n * n))
    for row in range(n):
        for col in range(n):
            s = row * n + col
            for a, (dr, dc) in moves.items():
                r2, c2 = min(max(row + dr, 0), n - 1), min(max(col + dc, 0), n - 1)
                P[s, a, r2 * n + c2] += 1.0 - slip
                P[s, a, s] += slip
    return P


def coordinates(n: int) -> np.ndarray:
    """Features ``(n * n, 2)``: row and column scaled to [-1, 1]."""
    rows, cols = np.divmod(np.arange(n * n), n)
    return np.stack([rows, cols], axis=1) / ((n - 1) / 2) - 1.0


def sample_demos(P, reward, gamma, n_traj, length, seed) -> np.ndarray:
    """Trajectories ``(n_traj, length, 2)`` of an expert acting by the MaxEnt policy of ``reward``."""
    rng = np.random.default_rng(seed)
    _, q = mdp.soft_value_iteration(P, reward, gamma, horizon=length)
    policy = mdp.maxent_policy(q)
    demos = np.zeros((n_traj, length, 2), dtype=np.int64)
    for k in range(n_traj):
        s = rng.integers(P.shape[0])
        for t in range(length):
            a = rng.choice(P.shape[1], p=policy[t, s])
            demos[k, t] = s, a
            s = rng.choice(P.shape[0], p=P[s, a])
    return demos


@pytest.fixture(scope="module")
def ring_world():
    """Objectworld-like: reward 1 on a ring of radius 3 around the centre of a 9 x 9 grid.

    The features are the two coordinates; the reward depends on the distance to the centre, which
    is not monotone in either, so no linear reward over the features expresses it.
    """
    n, gamma = 9, 0.9
    P = slippery_grid(n)
    rows, cols = np.divmod(np.arange(n * n), n)
    true = (np.abs(np.hypot(rows - 4, cols - 4) - 3.0) < 0.75).astype(float)
    demos = sample_demos(P, 5.0 * true, gamma, n_traj=64, length=20, seed=0)
    return transition_operator.as_operator(P), coordinates(n), true, demos, gamma


# ---------------------------------------------------------------------------------------------
# Demo statistics and recovery metrics, by hand
# ---------------------------------------------------------------------------------------------


def test_empirical_svf_and_start_distribution_by_hand():
    demos = np.array([[[0, 1, 9], [2, 0, 9], [2, 1, 9]], [[1, 0, 9], [2, 0, 9], [0, 0, 9]]])
    np.testing.assert_allclose(problem.empirical_svf(demos, 4), [1.0, 0.5, 1.5, 0.0])  # counts / 2 trajectories
    np.testing.assert_allclose(problem.empirical_svf(demos, 4, horizon=1), [0.5, 0.5, 0.0, 0.0])
    np.testing.assert_allclose(problem.start_distribution(demos, 4), [0.5, 0.5, 0.0, 0.0])


def test_reward_correlation_by_hand():
    assert metrics.reward_correlation([1, 2, 3], [2, 4, 6]) == pytest.approx(1.0)
    assert metrics.reward_correlation([1, 2, 3], [3, 2, 1]) == pytest.approx(-1.0)
    # Centred: (-1, 0, 1) and (-1, 1, 0): dot 1, norms^2 2 and 2 -> 1/2.
    assert metrics.reward_correlation([1, 2, 3], [1, 3, 2]) == pytest.approx(0.5)
    assert np.isnan(metrics.reward_correlation([1, 2, 3], [5, 5, 5]))


def test_action_agreement_by_hand():
    q = np.array([[0.0, 1.0], [2.0, 1.0], [0.5, 0.5]])  # argmax: 1, 0, 0 (tie -> lowest)
    demos = np.array([[[0, 1], [1, 1], [2, 0], [2, 1]]])  # agree, disagree, agree, disagree
    assert metrics.action_agreement(q, demos) == pytest.approx(0.5)
    assert metrics.action_agreement(np.array([1, 1, 1]), demos) == pytest.approx(0.75)


# ---------------------------------------------------------------------------------------------
# The gradient the fits follow
# ---------------------------------------------------------------------------------------------


def test_expected_svf_is_the_gradient_of_the_soft_value():
    # d E_start[V_0] / d r(s) = E[visits to s] for gamma = 1, so mu_demo - E[mu] is the gradient of
    # the MaxEnt log-likelihood mu_demo . r - E_start[V_0]. Central finite differences, by hand.
    rng = np.random.default_rng(0)
    P = rng.dirichlet(np.ones(6) * 0.5, size=(6, 3))
    r, start, T, h = rng.normal(size=6), rng.dirichlet(np.ones(6)), 7, 1e-6

    def log_z(reward):
        v, _ = mdp.soft_value_iteration(P, reward, 1.0, horizon=T)
        return start @ v[0]

    numeric = [(log_z(r + h * e) - log_z(r - h * e)) / (2 * h) for e in np.eye(6)]
    svf, _ = mdp.maxent_forward_backward(P, r, 1.0, start, T)
    np.testing.assert_allclose(svf, numeric, rtol=1e-6)


def test_log_likelihood_curve_is_the_objective_for_deterministic_dynamics():
    # Deterministic dynamics and gamma = 1: the demos' action log-likelihood telescopes to
    # (mu_demo . r - E_start[V_0]) / T. With lr = 0 the reward stays at its initial value.
    P, phi = branch(), np.eye(3)
    demos = np.array([[[0, 0], [1, 0], [1, 1]], [[0, 1], [2, 0], [2, 0]]])
    fit = irl.maxent_irl(phi, P, demos, 1.0, epochs=1, lr=0.0, seed=3, return_history=True)
    v, _ = mdp.soft_value_iteration(P, fit.reward, 1.0, horizon=3)
    objective = (problem.empirical_svf(demos, 3) @ fit.reward - problem.start_distribution(demos, 3) @ v[0]) / 3
    assert fit.history["log_likelihood"][0] == pytest.approx(objective, rel=1e-6)


# ---------------------------------------------------------------------------------------------
# The fit's fast path against a plain dense reference
# ---------------------------------------------------------------------------------------------


def reference_epoch(P, reward, gamma, demos, horizon):
    """One epoch's planning written plainly over a dense ``P``, states first: ``(E[mu], dL/dr, L)``.

    The soft values by ``logsumexp``, the policy, ``E[mu]`` and the gradient of the demos' mean
    action log-likelihood ``(mu_demo + sum_t pi_t m_t) / T`` of shipstudy.irl.maxent's docstring, each
    step an ``einsum`` over ``P``; ``E[mu]`` and the gradient per state and action ``(n, A)`` (summed over
    actions for a reward per state).
    """
    n, n_actions, _ = P.shape
    r = reward[:, None] * np.ones(n_actions) if reward.ndim == 1 else reward
    q, v = np.zeros((horizon, n, n_actions)), np.zeros((horizon + 1, n))
    for t in range(horizon - 1, -1, -1):
        q[t] = r + (gamma * P @ v[t + 1] if t < horizon - 1 else 0.0)
        top = q[t].max(axis=1)
        v[t] = top + np.log(np.exp(q[t] - top[:, None]).sum(axis=1))
    pi = np.exp(q - v[:horizon, :, None])
    s, a, k = demos[:, :horizon, 0], demos[:, :horizon, 1], len(demos)
    sources = np.zeros((horizon, n))
    for t in range(horizon):
        sources[t] -= np.bincount(s[:, t], minlength=n) / k
        if t:
            sources[t] += gamma * P[s[:, t - 1], a[:, t - 1]].mean(axis=0)
    d, m = np.bincount(s[:, 0], minlength=n) / k, sources[0]
    svf, swept = np.zeros(n), np.zeros((n, n_actions))
    for t in range(horizon):
        svf += d
        swept += pi[t] * m[:, None]
        if t + 1 < horizon:
            d = np.einsum("s,sa,sax->x", d, pi[t], P)
            m = sources[t + 1] + gamma * np.einsum("sa,sax->x", pi[t] * m[:, None], P)
    mu_sa = problem.empirical_sa_visits(demos, n, n_actions, horizon)
    grad = (mu_sa + swept) / horizon
    log_likelihood = np.log(pi[np.arange(horizon), s, a]).mean()
    return svf, (grad if reward.ndim == 2 else grad.sum(axis=1)), log_likelihood


def test_likelihood_gradient_matches_the_plain_dense_reference(ring_world):
    op, _, _, demos, gamma = ring_world
    P = op.to_numpy()
    rng = np.random.default_rng(2)
    for reward in (rng.normal(size=op.n_states), rng.normal(size=(op.n_states, op.n_actions))):
        _, expected, _ = reference_epoch(P, reward, gamma, demos, 12)
        for path in (transition_operator.as_operator(P, sparse=True), transition_operator.as_operator(P, sparse=False)):
            got = irl.likelihood_gradient(path, reward, gamma, demos, horizon=12)
            np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-13)


def test_deep_fit_follows_the_plain_dense_reference_epoch_by_epoch(ring_world):
    # The same network, seed and Adam, stepped by the reference's gradient, on the standardised
    # features: the fit's rewards and training curves are the reference's, on both operators.
    op, phi, _, demos, gamma = ring_world
    P, epochs, lr, l2 = op.to_numpy(), 8, 0.01, 1e-4
    with torch.random.fork_rng(devices=[]):  # the fit's network: built under its seed (3 below)
        torch.manual_seed(3)
        model = forms.build("state", phi.shape[1], (16, 16))
    optimiser = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=l2)
    inputs, curves = torch.from_numpy(problem.standardised(phi).astype(np.float32)), []
    mu = problem.empirical_svf(demos, op.n_states)
    for _ in range(epochs):
        reward = model(inputs)
        svf, grad, log_likelihood = reference_epoch(P, reward.detach().double().numpy(), gamma, demos, 20)
        curves.append((log_likelihood, np.abs(mu - svf).sum() / 20))
        optimiser.zero_grad()
        reward.backward(-torch.from_numpy(grad).float())
        optimiser.step()
    expected = model(inputs).detach().double().numpy()
    for path in (transition_operator.as_operator(P, sparse=True), transition_operator.as_operator(P, sparse=False)):
        fit = irl.deep_maxent_irl(phi, path, demos, gamma, epochs=epochs, lr=lr, hidden=(16, 16), l2=l2, seed=3,
                                  return_history=True)
        # The curves are float64 sums (equal to rounding); the network is float32, where a gradient
        # differing in its 16th digit rounds alike almost always (a float32 ulp is 6e-8).
        np.testing.assert_allclose(fit.history["log_likelihood"], [c[0] for c in curves], rtol=1e-12)
        np.testing.assert_allclose(fit.history["svf_gap"], [c[1] for c in curves], rtol=1e-12)
        np.testing.assert_allclose(fit.reward, expected, rtol=1e-6, atol=1e-7)


def test_fit_log_likelihood_is_the_demo_log_likelihood(ring_world):
    # The fit's curve sums over the demos' distinct (t, a, s) cells; demo_log_likelihood over every step.
    op, _, _, demos, gamma = ring_world
    pb = problem.prepare(np.zeros((op.n_states, 1)), op, demos, 15)
    r = torch.from_numpy(np.random.default_rng(4).normal(size=op.n_states))
    log_policy = mdp.maxent_log_policy(op, r, gamma, 15)
    expected = problem.demo_log_likelihood(log_policy.transpose(1, 2).numpy(), demos, 15)
    assert pb.log_likelihood(log_policy) == pytest.approx(expected, rel=1e-13)
    assert pb.cells[1].sum().item() == pytest.approx(1.0) and len(pb.cells[0]) < demos.shape[0] * 15


# ---------------------------------------------------------------------------------------------
# Recovery
# ---------------------------------------------------------------------------------------------


def test_linear_maxent_recovers_a_linear_reward():
    n, gamma = 6, 0.9
    P, phi = slippery_grid(n), coordinates(n)
    true = phi @ np.array([1.0, 0.5])
    demos = sample_demos(P, 5.0 * true, gamma, n_traj=48, length=15, seed=1)
    learned = irl.maxent_irl(phi, P, demos, gamma, epochs=80, lr=0.1, seed=0)
    assert metrics.reward_correlation(true, learned) > 0.99
    assert mdp.expected_value_difference(P, true, learned, gamma) < 1e-6


def test_maxent_with_one_hot_features_prefers_the_demonstrated_sink():
    demos = np.array([[[0, 0], [1, 0], [1, 1], [1, 0]]] * 5)  # always 0 -> 1, then stay
    reward = irl.maxent_irl(np.eye(3), branch(), demos, 0.9, epochs=50, lr=0.1, seed=0)
    assert reward[1] > reward[2] + 0.5


def test_deep_irl_beats_linear_on_a_nonlinear_reward(ring_world):
    op, phi, true, demos, gamma = ring_world
    linear = irl.maxent_irl(phi, op, demos, gamma, epochs=100, lr=0.1, seed=0)
    deep = irl.deep_maxent_irl(phi, op, demos, gamma, epochs=150, lr=0.01, hidden=(32, 32), l2=1e-4, seed=0)
    evd_linear = mdp.expected_value_difference(op, true, linear, gamma)
    evd_deep = mdp.expected_value_difference(op, true, deep, gamma)
    # The best policy is worth 8.8 on average over start states; linear MaxEnt, whose reward can
    # only tilt the grid, heads for an edge, off the ring, and loses about 7.5 of it.
    assert evd_linear > 3.0
    assert evd_deep < 0.25 * evd_linear
    assert metrics.reward_correlation(true, deep) > metrics.reward_correlation(true, linear) + 0.3


def test_deep_irl_with_one_hot_features_finds_the_ring(ring_world):
    op, _, true, demos, gamma = ring_world
    reward = irl.deep_maxent_irl(np.eye(op.n_states), op, demos, gamma, epochs=100, lr=0.003, seed=0)
    ring = true > 0
    assert reward[ring].mean() > reward[~ring].mean() + 1.0
    assert mdp.expected_value_difference(op, true, reward, gamma) < 0.5


def test_history_records_a_closing_visitation_gap(ring_world):
    op, phi, _, demos, gamma = ring_world
    fit = irl.deep_maxent_irl(phi, op, demos, gamma, epochs=120, lr=0.01, seed=0, return_history=True)
    assert isinstance(fit, irl.IRLResult) and fit.reward.shape == (op.n_states,)
    assert all(len(curve) == 120 for curve in fit.history.values())
    assert fit.history["svf_gap"][-1] < 0.5 * fit.history["svf_gap"][0]
    assert fit.history["log_likelihood"][-1] > fit.history["log_likelihood"][0]
    assert fit.params["method"] == "deep_maxent/wulfmeier" and fit.params["horizon"] == 20


def test_fits_are_reproducible_by_seed(ring_world):
    op, phi, _, demos, gamma = ring_world
    a, b, c = (irl.deep_maxent_irl(phi, op, demos, gamma, epochs=5, seed=s) for s in (7, 7, 8))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


def test_inputs_are_validated(ring_world):
    op, phi, _, demos, gamma = ring_world
    with pytest.raises(ValueError, match="variant"):
        irl.deep_maxent_irl(phi, op, demos, gamma, epochs=1, variant="theano")
    with pytest.raises(ValueError, match="l1"):
        irl.deep_maxent_irl(phi, op, demos, gamma, epochs=1, l1=0.1)
    with pytest.raises(ValueError, match="horizon"):
        irl.deep_maxent_irl(phi, op, demos, gamma, epochs=1, horizon=demos.shape[1] + 1)
    with pytest.raises(ValueError, match="features"):
        irl.maxent_irl(phi[:-1], op, demos, gamma, epochs=1)
    with pytest.raises(ValueError, match="out of range"):
        irl.maxent_irl(phi, op, demos + np.array([0, 5]), gamma, epochs=1)
    with pytest.raises(ValueError, match="finite"):
        irl.deep_maxent_irl(np.where(phi > 0.9, np.nan, phi), op, demos, gamma, epochs=1)
    with pytest.raises(ValueError, match="backward"):
        irl.deep_maxent_irl(phi, op, demos, gamma, epochs=1, backward="infinite")
    with pytest.raises(ValueError, match="activation"):
        irl.deep_maxent_irl(phi, op, demos, gamma, epochs=1, activation="tanh")
    for option in ({"standardise": True}, {"activation": "relu"}, {"backward": "stationary"}):
        with pytest.raises(ValueError, match="wulfmeier variant only"):
            irl.deep_maxent_irl(phi, op, demos, gamma, epochs=1, variant="alger", **option)


# ---------------------------------------------------------------------------------------------
# The standardised features (issue 28)
# ---------------------------------------------------------------------------------------------


def test_standardised_features_by_hand():
    phi = np.array([[1.0, 0.0, 5.0], [2.0, 1.0, 5.0], [3.0, 0.0, 5.0], [6.0, 0.0, 5.0]])
    out = problem.standardised(phi)
    mean, sd = 3.0, np.sqrt((4 + 1 + 0 + 9) / 4)  # the continuous column: mean 3, population sd
    np.testing.assert_allclose(out[:, 0], (phi[:, 0] - mean) / sd)
    np.testing.assert_array_equal(out[:, 1], phi[:, 1])  # an indicator is kept
    np.testing.assert_array_equal(out[:, 2], 0.0)  # a constant column carries nothing
    np.testing.assert_array_equal(problem.standardised(np.eye(4)), np.eye(4))  # one-hot: unchanged


def test_standardise_feeds_the_network_the_standardised_features(ring_world):
    # The option is exactly a fit on the standardised features given as they are; one-hot inputs
    # keep their sparse first layer.
    op, phi, _, demos, gamma = ring_world
    a = irl.deep_maxent_irl(phi, op, demos, gamma, epochs=5, lr=0.01, hidden=(8,), seed=2)
    b = irl.deep_maxent_irl(problem.standardised(phi), op, demos, gamma, epochs=5, lr=0.01, hidden=(8,), seed=2,
                            standardise=False)
    c = irl.deep_maxent_irl(phi, op, demos, gamma, epochs=5, lr=0.01, hidden=(8,), seed=2, standardise=False)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert problem.prepare(np.eye(op.n_states), op, demos, None, standardise=True).inputs.is_sparse


# ---------------------------------------------------------------------------------------------
# The Theano library's variant
# ---------------------------------------------------------------------------------------------


def library_fit_by_hand(P, phi, demos, gamma, weights, epochs, lr, l1, l2):
    """Alger's ``deep_maxent.irl`` written out in NumPy, from its source, for a tiny MDP: the z-scored
    rewards ``(epochs, n_states)`` it computes and the visitation gaps ``sum |mu_demo - E[mu]| / T``.

    The hidden layers' gradients are back-propagated by hand through the sigmoid layers and the
    z-scoring (population std); ``weights`` ``[W_1, b_1, ..., alpha]`` are float64 arrays.
    """
    n, (n_traj, T) = P.shape[0], demos.shape[:2]
    mu_demo = np.bincount(demos[:, :, 0].ravel(), minlength=n) / n_traj
    start = np.bincount(demos[:, 0, 0], minlength=n) / n_traj
    *hidden, alpha = [np.array(w, float) for w in weights]
    rewards, gaps = [], []
    for _ in range(epochs):
        hs = [phi]
        for W, b in zip(hidden[::2], hidden[1::2]):
            hs.append(1.0 / (1.0 + np.exp(-(hs[-1] @ W.T + b))))
        raw = hs[-1] @ alpha
        centred, sd = raw - raw.mean(), raw.std()
        r = centred / sd
        v = np.zeros(n)  # hard-max value iteration, reward on arrival, stopped on the last state's change
        for _ in range(1000):
            v_new = (P @ (r + gamma * v)).max(axis=1)
            change, v = abs(v_new[-1] - v[-1]), v_new
            if change < 1e-2:
                break
        q = P @ (r + gamma * v)
        policy = np.exp(q - q.max(axis=1, keepdims=True))
        policy /= policy.sum(axis=1, keepdims=True)
        svf, d_t = np.zeros(n), start
        for _ in range(T):
            svf, d_t = svf + d_t, np.einsum("s,sa,sat->t", d_t, policy, P)
        d = mu_demo - svf
        rewards.append(r)
        gaps.append(np.abs(d).sum() / T)
        # gradient of d . z(raw) with respect to raw, then down the sigmoid layers
        delta = ((d - d.mean()) / sd - centred * (centred @ d) / (n * sd**3))[:, None] * alpha[None, :]
        grads = []
        for k in range(len(hidden) // 2 - 1, -1, -1):
            W, out = hidden[2 * k], hs[k + 1]
            pre = delta * out * (1.0 - out)
            grads[:0] = [pre.T @ hs[k], pre.sum(axis=0)]
            delta = pre @ W
        grads = [g - n * (l1 * np.abs(p).sum() + l2 * (p**2).sum()) for g, p in zip(grads, hidden)]
        grads.append(hs[-1].T @ d)  # the output weights: no penalty, not through the z-scoring
        hidden, alpha = ([p + lr * g / (1e-6 + np.abs(g)) for p, g in zip(hidden, grads[:-1])],
                         alpha + lr * grads[-1] / (1e-6 + np.abs(grads[-1])))
    return np.array(rewards), np.array(gaps)


def library_weights(n_features: int, hidden: tuple[int, ...], seed: int) -> list[np.ndarray]:
    """The library's initial weights as documented: ``W_1, b_1, ..., alpha``, each ``N(0, 1)``, drawn
    in that order from one torch generator seeded with ``seed``."""
    gen, weights, width = torch.Generator().manual_seed(seed), [], n_features
    for h in hidden:
        weights += [torch.randn(h, width, generator=gen), torch.randn(h, generator=gen)]
        width = h
    return [w.double().numpy() for w in weights + [torch.randn(width, generator=gen)]]


@pytest.mark.parametrize("features, hidden", [("coordinates", (3,)), ("coordinates", (3, 2)), ("one-hot", ())])
def test_alger_variant_is_the_library_written_out_by_hand(features, hidden):
    # A 3 x 3 grid, demos drawn towards the east column, 4 epochs: the returned reward is the
    # by-hand library's z-scored reward of the last epoch (computed before that epoch's update),
    # and every epoch's visitation gap is the by-hand one. With hidden layers the penalties count:
    # without them the by-hand reward differs, so the default L1 = L2 = 0.1 is what is checked.
    n, gamma, epochs, lr, seed = 3, 0.9, 4, 0.05, 3
    P = slippery_grid(n)
    demos = sample_demos(P, 2.0 * (np.arange(n * n) % n == n - 1), gamma, n_traj=6, length=5, seed=1)
    phi = coordinates(n) if features == "coordinates" else np.eye(n * n)
    fit = irl.deep_maxent_irl(phi, P, demos, gamma, epochs=epochs, lr=lr, hidden=hidden, seed=seed,
                              variant="alger", return_history=True)
    assert fit.params["l1"] == fit.params["l2"] == 0.1  # the library's defaults
    rewards, gaps = library_fit_by_hand(P, phi, demos, gamma, library_weights(phi.shape[1], hidden, seed), epochs,
                                        lr, 0.1, 0.1)
    np.testing.assert_allclose(fit.reward, rewards[-1], rtol=0, atol=1e-10)
    np.testing.assert_allclose(fit.history["svf_gap"], gaps, rtol=0, atol=1e-10)
    assert not np.allclose(rewards[-1], rewards[-2])  # the epochs moved the reward: the epoch returned matters
    if hidden:
        unpenalised, _ = library_fit_by_hand(P, phi, demos, gamma, library_weights(phi.shape[1], hidden, seed),
                                             epochs, lr, 0.0, 0.0)
        assert np.abs(unpenalised[-1] - rewards[-1]).max() > 0.1


def test_alger_update_is_a_sign_step_with_the_penalty_value_subtracted():
    # Two states, features 0 and 1, one sigmoid unit: with two states the z-scored reward is +-1
    # whatever the weights, so the hidden gradient is 0 (up to rounding) and only the penalty's
    # value is left: g = -2 (l1 (|W| + |b|) + l2 (W^2 + b^2)) < 0 for each hidden tensor, so W and b
    # both fall by lr, W = -0.5 away from zero (weight decay, -l2 W > 0, would raise it).
    # The output weight's gradient is h^T d = h(0) - h(1) for d = (1, -1), a sign step of lr.
    w, b, alpha = torch.tensor([[-0.5]]), torch.tensor([0.2]), torch.tensor([1.5])
    phi, d = torch.tensor([[0.0], [1.0]], dtype=torch.float64), torch.tensor([1.0, -1.0], dtype=torch.float64)
    params = [p.double().requires_grad_() for p in (w, b, alpha)]
    h, reward = alger.forward(phi, params)
    np.testing.assert_allclose(reward.detach().numpy(), [1.0, -1.0])  # alpha > 0, h falls with phi
    alger.step(params, h.detach(), reward, d, 0.01, 0.1, 0.1)
    sign_h = np.sign(1 / (1 + np.exp(-0.2)) - 1 / (1 + np.exp(0.3)))  # h(0) - h(1) > 0
    np.testing.assert_allclose([p.item() for p in params], [-0.5 - 0.01, 0.2 - 0.01, 1.5 + 0.01 * sign_h], atol=1e-6)
    # Without penalties the hidden gradient is 0 and g / (1e-6 + |g|) leaves W and b where they were.
    params = [p.double().requires_grad_() for p in (w, b, alpha)]
    h, reward = alger.forward(phi, params)
    alger.step(params, h.detach(), reward, d, 0.01, 0.0, 0.0)
    np.testing.assert_allclose([p.item() for p in params[:2]], [-0.5, 0.2])


def test_alger_value_iteration_stops_when_the_last_state_settles():
    # Branch MDP, reward (0, 1, 0) on arrival; state 2 (the last) is a zero-reward sink, so its value
    # does not change in the first sweep and iteration stops there: v = (1, 1, 0), the library's
    # v(s) = max_a sum_s' P (r(s') + gamma v(s')) after one sweep from 0. Then
    # Q(0, .) = (r(1) + gamma v(1), r(2) + gamma v(2)) = (1 + gamma, 0): far from the converged
    # (1 / (1 - gamma), 0).
    gamma = 0.9
    op = transition_operator.as_operator(branch())
    log_policy = alger.log_policy(op, torch.tensor([0.0, 1.0, 0.0], dtype=torch.float64), gamma, 1e-2)
    p_to_1 = 1.0 / (1.0 + np.exp(-(1.0 + gamma)))
    np.testing.assert_allclose(np.exp(log_policy[:, 0].numpy()), [p_to_1, 1 - p_to_1], rtol=1e-12)
