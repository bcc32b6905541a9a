"""A plain NumPy Maximum Entropy Deep IRL (Wulfmeier et al. 2015, Algorithm 1): the tests' reference.

Written for the tests from the algorithm's description in issue 28, apart from the package (no torch,
no ``shipstudy`` import): a ReLU MLP with its gradient worked by hand, Adam as torch defines it
(weight decay added to the gradient), infinite-horizon soft value iteration to a tolerance of 1e-6
(each epoch from the last one's values), the MaxEnt policy's expected state visits over the demos' length from their
start states, and the update ``dr/dtheta . (mu_demo - E[mu])`` with visits counted per trajectory.
"""

from __future__ import annotations

import numpy as np


def init_mlp(sizes: list[int], rng: np.random.Generator) -> list[np.ndarray]:
    """Weights and biases, each drawn from U(-1/sqrt(fan_in), 1/sqrt(fan_in)) (PyTorch's default law)."""
    params = []
    for fan_in, fan_out in zip(sizes[:-1], sizes[1:]):
        bound = 1.0 / np.sqrt(fan_in)
        params += [rng.uniform(-bound, bound, (fan_in, fan_out)), rng.uniform(-bound, bound, fan_out)]
    return params


def forward(params: list[np.ndarray], x: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
    """The MLP's output ``(n,)`` and every layer's input (kept for the backward pass)."""
    inputs, h = [], x
    for i in range(0, len(params), 2):
        inputs.append(h)
        z = h @ params[i] + params[i + 1]
        h = np.maximum(z, 0.0) if i + 2 < len(params) else z
    return h[:, 0], inputs


def backward(params: list[np.ndarray], inputs: list[np.ndarray], d_out: np.ndarray) -> list[np.ndarray]:
    """Gradients of ``sum(d_out * output)`` in every parameter."""
    grads = [None] * len(params)
    g = d_out[:, None]
    for i in range(len(params) - 2, -1, -2):
        grads[i], grads[i + 1] = inputs[i // 2].T @ g, g.sum(axis=0)
        g = (g @ params[i].T) * (inputs[i // 2] > 0)  # through the ReLU that made this layer's input
    return grads


def soft_policy(P: np.ndarray, r: np.ndarray, gamma: float, v: np.ndarray,
                tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """The stationary MaxEnt policy ``(n_states, n_actions)`` of infinite-horizon soft value iteration
    started from the values ``v``, and the values; ``P`` is ``(n_states, n_actions, n_states)``."""
    n_states = P.shape[0]
    flat = P.reshape(-1, n_states)
    while True:
        q = r[:, None] + gamma * (flat @ v).reshape(n_states, -1)
        m = q.max(axis=1)
        new = m + np.log(np.exp(q - m[:, None]).sum(axis=1))
        done = np.abs(new - v).max() < tol
        v = new
        if done:
            break
    q = r[:, None] + gamma * (flat @ v).reshape(n_states, -1)
    return np.exp(q - v[:, None]), v


def fit(features: np.ndarray, P: np.ndarray, demos: np.ndarray, gamma: float = 0.9, epochs: int = 200,
        lr: float = 0.01, l2: float = 1e-4, hidden=(32, 32), seed: int = 0) -> np.ndarray:
    """The learned reward ``(n_states,)`` after ``epochs`` steps of Algorithm 1."""
    n_states = P.shape[0]
    flat = P.reshape(-1, n_states)  # row s * n_actions + a is P[s, a, :]
    states = demos[..., 0]
    mu_demo = np.bincount(states.ravel(), minlength=n_states) / len(demos)
    start = np.bincount(states[:, 0], minlength=n_states) / len(demos)
    params = init_mlp([features.shape[1], *hidden, 1], np.random.default_rng(seed))
    m1 = [np.zeros_like(p) for p in params]
    m2 = [np.zeros_like(p) for p in params]
    beta1, beta2, eps = 0.9, 0.999, 1e-8
    v = np.zeros(n_states)
    for t in range(1, epochs + 1):
        r, inputs = forward(params, features)
        policy, v = soft_policy(P, r, gamma, v)  # from the last epoch's values: the same fixed point, sooner
        d, mu = start.copy(), np.zeros(n_states)
        for _ in range(states.shape[1]):
            mu += d
            d = (d[:, None] * policy).ravel() @ flat  # sum_{s, a} d(s) pi(a | s) P[s, a, :]
        grads = backward(params, inputs, -(mu_demo - mu))  # descend the negative: ascend the gap
        for i, (p, g) in enumerate(zip(params, grads)):
            g = g + l2 * p
            m1[i] = beta1 * m1[i] + (1 - beta1) * g
            m2[i] = beta2 * m2[i] + (1 - beta2) * g * g
            p -= lr * (m1[i] / (1 - beta1**t)) / (np.sqrt(m2[i] / (1 - beta2**t)) + eps)
    return forward(params, features)[0]
