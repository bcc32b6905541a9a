"""Benchmark of the IRL stage (thesis §4.2.6): time per epoch and per full fit on the 1715 x 3 MDP.

Times :func:`shipstudy.irl.maxent.deep_maxent_irl` for a full fit (200 epochs, horizon 100, the
study's default settings) with the 4-feature representation against the :data:`FLOOR_SECONDS`
floor, beside, in the same run:

* a plain torch implementation of the same epoch on the same sparse CSR ``P``
  (:func:`plain_torch_epoch`: soft value iteration, then ``E[mu]`` and the likelihood sweep in
  separate loops, a new tensor every step, NumPy in and out), fitted with the same network, seed
  and Adam for a few epochs: the ratio of the two, and how far apart their rewards end;
* where one epoch's time goes (:func:`epoch_breakdown`): the backward soft value iteration, the
  policy, the forward pass (``E[mu]`` and the sweep), the demos' log-likelihood, the network;
* linear MaxEnt, the Theano-library variant (:mod:`shipstudy.irl.alger`) and the one-hot deep
  fit, once each; 1 against 2 solver threads; a plain NumPy epoch that loops over states and
  actions as the Theano library does (its full-fit time extrapolated).

Every figure is the median of repeats. On a shared machine the wall time grows with the load;
the CPU time is what the fit itself used (with one solver thread, about its wall time on an idle
machine), and both are printed.

Inputs: the study's transition matrix and expert demonstrations if the profile's artifacts exist
(``data/interim/PROFILE/transitions-plain.npz`` and ``demos-thr7-mirror.npz``; this script never
builds them); otherwise a synthetic sparse random ``P`` with ``--nnz`` nonzeros per (s, a) row
(default 6, as the full profile's ``P``: 5.9 per row, about 16 successors per state) and
random-walk demos of 100 steps. The script prints which.

Run: ``.venv/bin/python benchmarks/irl.py`` (``--help`` for the sizes); about a minute.
"""

from __future__ import annotations

import shipstudy  # noqa: F401  (first: shipstudy.determinism sets the CPU arithmetic before torch loads)

# isort: split
import argparse
import os
import statistics
import time

import numpy as np
import torch
from record import Record, verdict  # benchmarks/record.py, beside this file

from shipstudy import config, states
from shipstudy.irl import forms, maxent as irl, problem
from shipstudy.mdp import solvers, transition_operator

FLOOR_SECONDS = 3.0
"""Target for one full 1715-state deep fit (200 epochs, horizon 100) on the study machine's 2 cores [s]."""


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
# The plain torch reference epoch: the same arithmetic on the same sparse P, written plainly
# ---------------------------------------------------------------------------------------------


def plain_sources(op, demos, horizon, gamma) -> torch.Tensor:
    """``src_t = gamma * mean_n P[s_{t-1}, a_{t-1}, :] - mean_n onehot(s_t)``, ``(horizon, n_states)``."""
    n, k = op.n_states, len(demos)
    sources = torch.zeros(horizon, n, dtype=torch.float64)
    for t in range(horizon):
        sources[t] -= torch.from_numpy(np.bincount(demos[:, t, 0], minlength=n) / k)
        if t:
            chosen = np.bincount(demos[:, t - 1, 1] * n + demos[:, t - 1, 0], minlength=op.n_actions * n) / k
            sources[t] += gamma * torch.mv(op.matrix_t, torch.from_numpy(chosen))
    return sources


def plain_torch_epoch(op, reward: np.ndarray, gamma, start, sources, mu_demo, demos, horizon):
    """One epoch of the paper method, written plainly: ``(E[mu], dL/dr, log-likelihood)``, NumPy out.

    The soft value iteration by ``torch.logsumexp``, then ``E[mu]`` and the likelihood sweep in two
    loops, each step a new tensor, the log-likelihood by NumPy over every demo step: what
    :func:`shipstudy.irl.maxent.deep_maxent_irl` computes, before its buffers and fused loops.
    """
    n, n_actions, r = op.n_states, op.n_actions, torch.from_numpy(reward)
    q = torch.zeros(horizon, n_actions, n, dtype=torch.float64)
    v = torch.zeros(horizon, n, dtype=torch.float64)
    for t in range(horizon - 1, -1, -1):
        q[t] = r if t == horizon - 1 else r + gamma * torch.mv(op.matrix, v[t + 1]).view(n_actions, n)
        v[t] = torch.logsumexp(q[t], dim=0)
    log_pi = q - v[:, None]
    pi = log_pi.exp()
    d, svf = torch.from_numpy(start), torch.zeros(n, dtype=torch.float64)
    for t in range(horizon):
        svf = svf + d
        if t + 1 < horizon:
            d = torch.mv(op.matrix_t, (pi[t] * d).reshape(-1))
    m, swept = sources[0], torch.zeros(n, dtype=torch.float64)
    for t in range(horizon):
        swept = swept + m
        if t + 1 < horizon:
            m = sources[t + 1] + gamma * torch.mv(op.matrix_t, (pi[t] * m).reshape(-1))
    log_likelihood = problem.demo_log_likelihood(log_pi.transpose(1, 2).numpy(), demos, horizon)
    return svf.numpy(), (mu_demo + swept.numpy()) / horizon, log_likelihood


def plain_torch_fit(phi, op, demos, gamma, horizon, epochs, seed=0, lr=0.003, l2=1e-4, hidden=(32, 32)):
    """The deep fit's defaults stepped by :func:`plain_torch_epoch`: ``(reward, seconds per epoch)``."""
    with torch.random.fork_rng(devices=[]):  # the weights deep_maxent_irl draws for the same seed
        torch.manual_seed(seed)
        model = forms.build("state", phi.shape[1], hidden)
    optimiser = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=l2)
    inputs, demos = torch.from_numpy(phi.astype(np.float32)), demos[:, :horizon, :2].astype(np.int64)
    start, mu = problem.start_distribution(demos, op.n_states), problem.empirical_svf(demos, op.n_states)
    sources, seconds = plain_sources(op, demos, horizon, gamma), []
    with solvers.solver_threads():
        for _ in range(epochs):
            began = time.perf_counter()
            reward = model(inputs)
            _, grad, _ = plain_torch_epoch(op, reward.detach().double().numpy(), gamma, start, sources, mu, demos,
                                           horizon)
            optimiser.zero_grad()
            reward.backward(-torch.from_numpy(grad).float())
            optimiser.step()
            seconds.append(time.perf_counter() - began)
    return model(inputs).detach().double().numpy(), seconds


def epoch_breakdown(phi, op, demos, gamma, horizon, repeats: int = 20) -> dict[str, float]:
    """Median time [s] of each part of one deep fit epoch, run as the fit runs it (its private steps).

    The reward is the initial network's; the parts are the fit loop's calls, in its order.
    """
    pb = problem.prepare(phi, op, demos, horizon)
    model = forms.build("state", phi.shape[1], (32, 32))
    optimiser = torch.optim.Adam(model.parameters(), lr=0.0)
    sources = irl._likelihood_sources(op, pb.demos, horizon, gamma)
    start = torch.from_numpy(pb.start)
    values = (torch.empty(horizon, op.n_states, dtype=op.dtype),
              torch.empty(horizon, op.n_actions, op.n_states, dtype=op.dtype))
    policy, times = torch.empty_like(values[1]), {}

    def timed(name, run):
        began = time.perf_counter()
        out = run()
        times.setdefault(name, []).append(time.perf_counter() - began)
        return out

    with solvers.solver_threads():
        for _ in range(repeats):
            reward = timed("network forward", lambda: model(pb.inputs))
            r = reward.detach().double()
            log_pi = timed("backward soft value iteration", lambda: solvers.maxent_log_policy(op, r, gamma, horizon,
                                                                                          out=values))
            pi = timed("policy exp", lambda: irl._policy(log_pi, out=policy))
            visits = timed("forward E[mu] + likelihood sweep", lambda: irl._roll_forward(op, pi, start, sources,
                                                                                         gamma, False))
            timed("demo log-likelihood", lambda: pb.log_likelihood(log_pi))

            def step():
                optimiser.zero_grad()
                reward.backward(-(torch.from_numpy(pb.mu_demo / horizon) + visits[1] / horizon).float())
                optimiser.step()

            timed("network backward + Adam", step)
    return {name: statistics.median(t) for name, t in times.items()}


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


def time_solver_threads(op, demos, gamma, horizon, threads: int, repeats: int = 5) -> dict[int, float]:
    """Median wall time [s] of one MaxEnt forward-backward with 1 and with ``threads`` solver threads."""
    reward = np.random.default_rng(0).normal(size=op.n_states)
    start = problem.start_distribution(demos, op.n_states)
    chosen, times = solvers.SOLVER_THREADS, {1: [], threads: []}
    for _ in range(repeats):  # interleaved, so that both see the same load
        for n in times:
            solvers.SOLVER_THREADS = n
            began = time.perf_counter()
            solvers.maxent_forward_backward(op, reward, gamma, start, horizon)
            times[n].append(time.perf_counter() - began)
    solvers.SOLVER_THREADS = chosen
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
    check, _ = solvers.maxent_forward_backward(P, reward, gamma, problem.start_distribution(demos, len(phi)), horizon)
    return statistics.median(times), np.abs(check - first).max()


def parse_args() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--epochs", type=int, default=200)
    parser.add_argument("--horizon", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=3, help="full deep fits (median); the others run once")
    parser.add_argument("--reference-epochs", type=int, default=10, help="epochs of the plain torch reference")
    parser.add_argument("--numpy-epochs", type=int, default=1, help="NumPy reference epochs (median)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (the study machine has 2 cores)")
    parser.add_argument("--solver-threads", type=int, default=None,
                        help="shipstudy.mdp.solvers.SOLVER_THREADS (default: the library's, 1); 0 means all --threads")
    parser.add_argument("--trajectories", type=int, default=50)
    parser.add_argument("--nnz", type=int, default=6, help="synthetic P: nonzeros per (s, a) row")
    parser.add_argument("--gamma", type=float, default=0.9)
    parser.add_argument("--seed", type=int, default=0)
    return parser.parse_args()


def fit_runs(phi, op, demos, gamma, epochs, horizon) -> dict:
    """The fits timed once each, by name."""
    common = dict(epochs=epochs, horizon=horizon, return_history=True)
    return {
        "linear maxent": lambda: irl.maxent_irl(phi, op, demos, gamma, **common),
        "deep (alger)": lambda: irl.deep_maxent_irl(phi, op, demos, gamma, hidden=(3, 3), variant="alger", **common),
    }


def report_reference(phi, op, demos, g, h, e, deep, k) -> float:
    """The plain torch reference for ``k`` epochs against the library's fit: ratio and reward agreement
    (the reference is given the standardised features the library's deep fit feeds its network)."""
    reward, seconds = plain_torch_fit(problem.standardised(phi), op, demos, g, h, k)
    fast = irl.deep_maxent_irl(phi, op, demos, g, epochs=k, horizon=h)
    per_epoch = statistics.median(seconds[1:] or seconds)
    print(f"plain torch reference (same sparse CSR P, same network and seed, {k} epochs): epoch "
          f"{per_epoch * 1e3:.1f} ms, fit ({e} epochs, extrapolated) {per_epoch * e:.2f} s; the library's deep fit "
          f"{deep['epoch'] * 1e3:.1f} ms per epoch, {per_epoch / deep['epoch']:.2f}x faster; after {k} epochs the "
          f"rewards differ by at most {np.abs(reward - fast).max():.1e} (scale {np.abs(fast).max():.2f})")
    return per_epoch


def main() -> None:
    record = Record("irl", "the Deep MaxEnt fit")
    args = parse_args()
    torch.set_num_threads(args.threads)
    if args.solver_threads is not None:
        solvers.SOLVER_THREADS = args.solver_threads or args.threads
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads ({solvers.SOLVER_THREADS} in the IRL fits), "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f} at start")
    P, demos, source = load_problem(args)
    print(f"inputs: {source}")
    began = time.perf_counter()
    op = transition_operator.as_operator(P)
    nnz = op.matrix._nnz() if op.sparse else np.count_nonzero(P)
    print(f"P {P.shape}, {nnz / (P.shape[0] * P.shape[1]):.1f} nonzeros per row, {len(demos)} demos, "
          f"{'sparse CSR' if op.sparse else 'dense'} operator built in {time.perf_counter() - began:.2f} s")
    representations = {"4-feature": states.state_features(), "one-hot": states.one_hot_features()}
    phi, e, h, g = representations["4-feature"], args.epochs, min(args.horizon, demos.shape[1]), args.gamma
    irl.deep_maxent_irl(phi, op, demos, g, epochs=2, horizon=h)  # warm up torch

    deep = time_fit(lambda: irl.deep_maxent_irl(phi, op, demos, g, epochs=e, horizon=h, return_history=True),
                    args.repeats)
    print(f"deep (wulfmeier) 4-feature, {e} epochs, horizon {h}, median of {args.repeats}: epoch "
          f"{deep['epoch'] * 1e3:.1f} ms, fit {deep['fit']:.2f} s wall, {deep['cpu']:.2f} s CPU "
          f"(load {os.getloadavg()[0]:.1f})")
    plain = report_reference(phi, op, demos, g, h, e, deep, args.reference_epochs)
    parts = epoch_breakdown(phi, op, demos, g, h)
    print(f"where one epoch's {sum(parts.values()) * 1e3:.1f} ms go (medians of 20):")
    for name, seconds in parts.items():
        print(f"  {name:34s} {seconds * 1e3:6.2f} ms")

    print("other fits, once each:")
    others = {f"4-feature {name}": run for name, run in fit_runs(phi, op, demos, g, e, h).items()}
    others["one-hot deep (wulfmeier)"] = lambda: irl.deep_maxent_irl(representations["one-hot"], op, demos, g,
                                                                     epochs=e, horizon=h, return_history=True)
    for name, run in others.items():
        t = time_fit(run, 1)
        print(f"  {name:27s} epoch {t['epoch'] * 1e3:6.1f} ms   fit {t['fit']:6.2f} s wall, {t['cpu']:6.2f} s CPU")
    solver = time_solver_threads(op, demos, g, h, args.threads)
    timings = ", ".join(f"{n} solver thread(s) {seconds * 1e3:.1f} ms" for n, seconds in solver.items())
    print(f"one MaxEnt forward-backward: {timings}")

    print(f"NumPy loop reference ({args.numpy_epochs} epoch(s), 4-feature, deep (wulfmeier)) ...")
    np_epoch, gap = time_numpy_epochs(P, phi, demos, g, h, args.numpy_epochs, (32, 32))
    print(f"  NumPy loops: epoch {np_epoch:.2f} s, fit ({e} epochs, extrapolated) {np_epoch * e:.0f} s, "
          f"{np_epoch / deep['epoch']:.0f}x the library's epoch; its E[mu] matches shipstudy.mdp.solvers to {gap:.1e}")
    wall, cpu = ("meets" if deep[key] <= FLOOR_SECONDS else "MISSES" for key in ("fit", "cpu"))
    print(f"deep (wulfmeier) 4-feature full fit: {deep['fit']:.2f} s wall, {deep['cpu']:.2f} s CPU: {wall} the "
          f"{FLOOR_SECONDS:g} s floor in wall time, {cpu} it in CPU time")
    print(f"load average {os.getloadavg()[0]:.2f} at end")
    inputs = "the study's" if source.startswith("study") else "a synthetic"
    record.row(f"Deep MaxEnt fit, {e} epochs, horizon {h}, {inputs} {P.shape[0]} × {P.shape[1]} `P`",
               f"{deep['fit']:.2f} s ({deep['epoch'] * 1e3:.1f} ms/epoch; {deep['cpu']:.2f} s CPU)",
               f"plain torch sparse-CSR epoch: {plain * 1e3:.1f} ms", f"{plain / deep['epoch']:.2f}×",
               verdict(deep["fit"], FLOOR_SECONDS, higher_is_better=False, unit=" s"))
    record.row("one epoch, part by part", "; ".join(f"{name} {sec * 1e3:.1f} ms" for name, sec in parts.items()),
               "", "", "")
    record.row("the same epoch as NumPy loops over states and actions (as the Theano library)",
               f"{deep['epoch'] * 1e3:.1f} ms", f"NumPy loops: {np_epoch:.2f} s", f"{np_epoch / deep['epoch']:.0f}×")
    record.write()


if __name__ == "__main__":
    main()
