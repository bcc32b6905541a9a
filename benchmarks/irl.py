"""Benchmark of the IRL stage (thesis §4.2.6): time per epoch and per full fit on the 1715 x 3 MDP.

Times :func:`shipstudy.irl.maxent.deep_maxent_irl` (and linear MaxEnt, and the Theano-library variant of
:mod:`shipstudy.irl.alger`) for a full fit (200 epochs, horizon 100 by default) with the 4-feature and
the one-hot state representations, beside a plain NumPy implementation of the same epoch that loops over states and
actions as the Theano library does. The NumPy epoch runs only a few times; its full-fit time is
extrapolated. Every figure is the median of repeats, timed in the same run.

Inputs: the study's transition matrix and expert demonstrations if the profile's artifacts exist
(``data/interim/PROFILE/transitions-plain.npz`` and ``demos-thr7-mirror.npz``; this script never
builds them); otherwise a synthetic sparse random ``P`` with 20 nonzeros per row and random-walk
demos of 100 steps. The script prints which.

Run: ``.venv/bin/python benchmarks/irl.py`` (``--help`` for the sizes).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np
import torch

from shipstudy import config, states
from shipstudy.irl import maxent as irl, problem
from shipstudy.mdp import solvers as mdp

FLOOR_SECONDS = 10.0
"""Target for one full 1715-state fit (200 epochs, horizon 100) on the study machine's 2 cores [s]."""


# ---------------------------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------------------------


def synthetic_problem(n_traj: int, length: int, nnz: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Random ``P`` ``(1715, 3, 1715)`` with ``nnz`` successors per row, and random-walk demos."""
    rng = np.random.default_rng(seed)
    n, a = states.N_STATES, states.N_ACTIONS
    P = np.zeros((n, a, n))
    rows = np.repeat(np.arange(n * a), nnz)
    cols = np.argsort(rng.random((n * a, n)), axis=1)[:, :nnz].ravel()  # nnz distinct successors
    P.reshape(n * a, n)[rows, cols] = rng.random(n * a * nnz) + 0.05
    P /= P.sum(axis=2, keepdims=True)
    demos = np.zeros((n_traj, length, 2), dtype=np.int64)
    s = rng.integers(n, size=n_traj)
    cum = P.cumsum(axis=2)
    for t in range(length):
        act = rng.integers(a, size=n_traj)
        demos[:, t] = np.stack([s, act], axis=1)
        s = np.minimum((cum[s, act] < rng.random((n_traj, 1))).sum(axis=1), n - 1)
    return P, demos


def study_problem() -> tuple[np.ndarray, np.ndarray, str] | None:
    """The profile's stored transition matrix and expert demos, if both artifacts exist (never built here)."""
    try:
        from shipstudy.demos import demonstrations
        from shipstudy.mdp import transitions

        prof = config.profile()
        p_path = transitions.artifact_path(prof)
        d_path = demonstrations.artifact_path(prof, prof.grade_threshold, mirror=True)
        if not (p_path.exists() and d_path.exists()):
            return None
        with np.load(p_path) as zp, np.load(d_path) as zd:
            flat = np.zeros(states.N_STATES * states.N_ACTIONS * states.N_STATES, np.int64)
            flat[zp["count_index"]] = zp["count_value"]
            demos = zd["trajectories"]
        P = transitions.transition_matrix(flat.reshape(states.N_STATES, states.N_ACTIONS, states.N_STATES))
    except (ImportError, AttributeError, KeyError, OSError) as err:  # another stage's format moved on
        print(f"(study artifacts unreadable: {err!r})")
        return None
    return P, demos, f"study artifacts {p_path} and {d_path}"


def load_problem(args) -> tuple[np.ndarray, np.ndarray, str]:
    """The study's ``P`` and demos if present, else the synthetic problem; with a description."""
    found = study_problem()
    if found is not None:
        return found
    P, demos = synthetic_problem(args.trajectories, args.horizon, args.nnz, args.seed)
    return P, demos, (f"synthetic (no stored transitions and demos for PROFILE={config.profile().name} in "
                      f"{config.INTERIM}): sparse random P with {args.nnz} nonzeros per (s, a) row, "
                      f"{args.trajectories} random-walk demos of {args.horizon} steps")


# ---------------------------------------------------------------------------------------------
# The NumPy reference epoch: loops over states and actions, as the Theano library does
# ---------------------------------------------------------------------------------------------


def numpy_mlp(phi: np.ndarray, hidden: tuple[int, ...], seed: int) -> list[np.ndarray]:
    """Weights ``[W_1, b_1, ..., W_out, b_out]`` of an ELU MLP, ``W`` of shape ``(in, out)``."""
    rng = np.random.default_rng(seed)
    sizes = [phi.shape[1], *hidden, 1]
    weights = []
    for fan_in, fan_out in zip(sizes[:-1], sizes[1:]):
        bound = 1.0 / np.sqrt(fan_in)
        weights += [rng.uniform(-bound, bound, (fan_in, fan_out)), rng.uniform(-bound, bound, fan_out)]
    return weights


def numpy_reward_and_backprop(phi, weights, lr):
    """Forward pass; returns the reward ``(n_states,)`` and a function applying a gradient step."""
    acts, pre = [phi], []
    for k in range(0, len(weights) - 2, 2):
        z = acts[-1] @ weights[k] + weights[k + 1]
        pre.append(z)
        acts.append(np.where(z > 0, z, np.expm1(np.minimum(z, 0))))
    reward = (acts[-1] @ weights[-2] + weights[-1])[:, 0]

    def ascend(grad_reward: np.ndarray) -> None:
        g = grad_reward[:, None]
        for k in range(len(weights) - 2, -1, -2):
            weights[k] += lr * acts[k // 2].T @ g
            weights[k + 1] += lr * g.sum(axis=0)
            if k:
                z = pre[k // 2 - 1]
                g = (g @ weights[k].T) * np.where(z > 0, 1.0, np.exp(np.minimum(z, 0)))

    return reward, ascend


def numpy_epoch(P, phi, weights, demos, gamma, horizon, lr) -> np.ndarray:
    """One Deep MaxEnt IRL epoch with explicit loops over states and actions; returns ``E[mu]``."""
    n_states, n_actions, _ = P.shape
    reward, ascend = numpy_reward_and_backprop(phi, weights, lr)
    # Backward: finite-horizon soft value iteration.
    q = np.zeros((horizon, n_states, n_actions))
    v = np.zeros((horizon, n_states))
    for t in range(horizon - 1, -1, -1):
        for s in range(n_states):
            for a in range(n_actions):
                future = 0.0 if t == horizon - 1 else gamma * P[s, a].dot(v[t + 1])
                q[t, s, a] = reward[s] + future
            top = q[t, s].max()
            v[t, s] = top + np.log(np.exp(q[t, s] - top).sum())
    policy = np.exp(q - v[:, :, None])
    # Forward: expected state visitation frequencies from the demos' start states.
    d = problem.start_distribution(demos, n_states)
    svf = d.copy()
    for t in range(horizon - 1):
        nxt = np.zeros(n_states)
        for s in range(n_states):
            for a in range(n_actions):
                nxt += d[s] * policy[t, s, a] * P[s, a]
        d = nxt
        svf += d
    ascend((problem.empirical_svf(demos, n_states, horizon) - svf) / horizon)
    return svf


# ---------------------------------------------------------------------------------------------
# Timing
# ---------------------------------------------------------------------------------------------


def time_fit(run, repeats: int) -> dict[str, float]:
    """Medians over ``repeats`` full fits: wall time, process CPU time, and wall time per epoch [s].

    On a busy machine the wall time grows with the load; the CPU time is what the fit itself used
    (with one solver thread, about what its wall time would be on an idle machine).
    """
    walls, cpus, epochs = [], [], []
    for _ in range(repeats):
        wall, cpu = time.perf_counter(), time.process_time()
        fit = run()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
        epochs.append(statistics.median(np.diff([0.0, *fit.history["seconds"]])))
    return {"fit": statistics.median(walls), "cpu": statistics.median(cpus), "epoch": statistics.median(epochs)}


def time_solver_threads(op, demos, gamma, horizon, threads: int, repeats: int = 7) -> dict[int, float]:
    """Median wall time [s] of one MaxEnt forward-backward with 1 and with ``threads`` solver threads."""
    reward = np.random.default_rng(0).normal(size=op.n_states)
    start = problem.start_distribution(demos, op.n_states)
    chosen, times = mdp.SOLVER_THREADS, {1: [], threads: []}
    for _ in range(repeats):  # interleaved, so that both see the same load
        for n in times:
            mdp.SOLVER_THREADS = n
            began = time.perf_counter()
            mdp.maxent_forward_backward(op, reward, gamma, start, horizon)
            times[n].append(time.perf_counter() - began)
    mdp.SOLVER_THREADS = chosen
    return {n: statistics.median(t) for n, t in times.items()}


def time_numpy_epochs(P, phi, demos, gamma, horizon, n_epochs, hidden) -> tuple[float, np.ndarray]:
    """Median time of ``n_epochs`` NumPy reference epochs [s], and the first epoch's ``E[mu]``."""
    weights = numpy_mlp(phi, hidden, seed=0)
    times, first = [], None
    for _ in range(n_epochs):
        began = time.perf_counter()
        svf = numpy_epoch(P, phi, weights, demos, gamma, horizon, lr=0.0)
        times.append(time.perf_counter() - began)
        first = svf if first is None else first
    reward, _ = numpy_reward_and_backprop(phi, weights, 0.0)
    check, _ = mdp.maxent_forward_backward(P, reward, gamma, problem.start_distribution(demos, len(phi)), horizon)
    return statistics.median(times), np.abs(check - first).max()


def parse_args() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--epochs", type=int, default=200)
    parser.add_argument("--horizon", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=3, help="full fits per configuration (median)")
    parser.add_argument("--numpy-epochs", type=int, default=2, help="NumPy reference epochs (median)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (the study machine has 2 cores)")
    parser.add_argument("--solver-threads", type=int, default=None,
                        help="shipstudy.mdp.solvers.SOLVER_THREADS (default: the library's, 1); 0 means all --threads")
    parser.add_argument("--trajectories", type=int, default=50)
    parser.add_argument("--nnz", type=int, default=20)
    parser.add_argument("--gamma", type=float, default=0.9)
    parser.add_argument("--seed", type=int, default=0)
    return parser.parse_args()


def fit_runs(phi, op, demos, gamma, epochs, horizon) -> dict:
    """The fits timed for one state representation, by name."""
    common = dict(epochs=epochs, horizon=horizon, return_history=True)
    return {
        "deep (wulfmeier)": lambda: irl.deep_maxent_irl(phi, op, demos, gamma, **common),
        "linear maxent": lambda: irl.maxent_irl(phi, op, demos, gamma, **common),
        "deep (alger)": lambda: irl.deep_maxent_irl(phi, op, demos, gamma, hidden=(3, 3), variant="alger", **common),
    }


def main() -> None:
    args = parse_args()
    torch.set_num_threads(args.threads)
    if args.solver_threads is not None:
        mdp.SOLVER_THREADS = args.solver_threads or args.threads
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads ({mdp.SOLVER_THREADS} in the IRL fits), "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f} at start")
    P, demos, source = load_problem(args)
    print(f"inputs: {source}")
    began = time.perf_counter()
    op = mdp.as_operator(P)
    nnz = op.matrix._nnz() if op.sparse else np.count_nonzero(P)
    print(f"P {P.shape}, {nnz / (P.shape[0] * P.shape[1]):.1f} nonzeros per row, "
          f"{'sparse CSR' if op.sparse else 'dense'} operator built in {time.perf_counter() - began:.2f} s")
    representations = {"4-feature": states.state_features(), "one-hot": states.one_hot_features()}
    e, h, g = args.epochs, min(args.horizon, demos.shape[1]), args.gamma
    irl.deep_maxent_irl(representations["4-feature"], op, demos, g, epochs=2, horizon=h)  # warm up torch

    print(f"full fits ({e} epochs, horizon {h}), medians of {args.repeats}:")
    deep = {}
    for name, phi in representations.items():
        for method, run in fit_runs(phi, op, demos, g, e, h).items():
            t = time_fit(run, args.repeats)
            deep[name] = deep.get(name, t)  # the first method is deep (wulfmeier)
            print(f"  {name:9s} {method:17s} epoch {t['epoch'] * 1e3:6.1f} ms   fit {t['fit']:6.2f} s wall, "
                  f"{t['cpu']:6.2f} s CPU   (load {os.getloadavg()[0]:.1f})")
    solver = time_solver_threads(op, demos, g, h, args.threads)
    timings = ", ".join(f"{n} solver thread(s) {seconds * 1e3:.1f} ms" for n, seconds in solver.items())
    print(f"one MaxEnt forward-backward: {timings}")

    print(f"NumPy loop reference ({args.numpy_epochs} epochs, 4-feature, deep (wulfmeier)) ...")
    np_epoch, gap = time_numpy_epochs(P, representations["4-feature"], demos, g, h, args.numpy_epochs, (32, 32))
    print(f"  NumPy loops: epoch {np_epoch:.2f} s, fit ({e} epochs, extrapolated) {np_epoch * e:.0f} s; "
          f"its E[mu] matches shipstudy.mdp.solvers to {gap:.1e}")
    for name, t in deep.items():
        verdict = "meets" if t["fit"] < FLOOR_SECONDS else "MISSES"
        print(f"  {name} deep (wulfmeier): torch epoch {np_epoch / t['epoch']:.0f}x faster than the NumPy loops; "
              f"full fit {t['fit']:.2f} s wall ({t['cpu']:.2f} s CPU) {verdict} the {FLOOR_SECONDS:.0f} s floor")
    print(f"load average {os.getloadavg()[0]:.2f} at end")


if __name__ == "__main__":
    main()
