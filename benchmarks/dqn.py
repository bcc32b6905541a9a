"""Benchmark: DQN training and environment stepping, the compiled world against the NumPy reference, in one run.

Prints, medians of a few repeats, each against its reference in the same run:

* stepping only (random actions, no learning): the batched environment (:class:`shipstudy.agents.vecenv.ShipVecEnv`,
  32 environments) and the gymnasium environment (``gym.make``, one environment), each compiled
  (:mod:`shipstudy.sim.world_compiled`, the default) and on the NumPy reference (``compiled=False``);
* DQN training (:func:`shipstudy.agents.dqn.train` on the ship task, ground-truth reward, random
  encounters): simulator steps per second with the compiled and the NumPy world, and with one environment;
* the learner alone: the time of one gradient step (:func:`shipstudy.agents.dqn.td_update` at the task's
  batch size and network) and the training rate it allows at the task's gradient steps per simulator step
  (the bound no faster simulator can lift);
* three replicates (seeds) trained as one ensemble (:func:`shipstudy.agents.ensemble.train`) against the same
  three trained one by one (:func:`shipstudy.agents.dqn.train`), alternately, their aggregate rate and their
  learning curves side by side (bit for bit the same); the ensemble's gradient step against three single ones
  and against the ``torch.func`` way of batching (``stack_module_state`` with ``vmap``);
* the time the profiles' budgets take at the measured rate.

Run: ``.venv/bin/python benchmarks/dqn.py`` (``... benchmarks/dqn.py replicates``: the ensemble section alone).
"""

from __future__ import annotations

import shipstudy  # noqa: F401  (first: shipstudy.determinism sets the CPU arithmetic before torch loads)

# isort: split
import copy
import os
import statistics
import sys
import time

import gymnasium as gym
import numpy as np
import torch
from record import Record, num, verdict  # benchmarks/record.py, beside this file
from torch.nn import functional as F

from shipstudy import config
from shipstudy.agents import corridor, dqn, ensemble, task, training_situations, vecenv
from shipstudy.agents.plots import learning_curve
from shipstudy.school import groundtruth
from shipstudy.sim import world

REPEATS = 3
BATCHED_STEPS = 40_000
"""Simulator steps per batched training run."""
SINGLE_STEPS = 4_000
"""Simulator steps per single-environment training run."""
RAW_STEPS = 20_000
"""Simulator steps of the stepping-only comparison (compiled; the NumPy reference takes a fifth)."""
FLOOR_TRAINING, FLOOR_GYM = 15_000, 10_000
"""The floors the study holds itself to: DQN training and gymnasium env steps per second on its machine."""
FLOOR_REPLICATES = 15_000
"""The floor of aggregate simulator steps per second of three replicates trained at once."""
REPLICATE_SEEDS = (0, 1, 2)
"""The seeds of the three replicates of the ensemble comparison."""


def training_rate(n_envs: int, steps: int, seed: int, compiled: bool = True) -> float:
    """Simulator steps per second of one short DQN training run with ``n_envs`` environments."""
    ship = task.ShipTask(n_envs=n_envs)
    table = groundtruth.reward_vector()
    sampler = training_situations.encounter_sampler(None, ship.max_vessels)
    env = task.ship_env(table, sampler, ship, n_slots=ship.max_vessels, compiled=compiled)
    prof = config.Profile(name="bench", dqn_steps=steps)
    cfg = task.dqn_config(prof, ship, seed=seed, learning_starts=0)
    start = time.perf_counter()
    dqn.train(env, cfg, progress=False)
    return cfg.total_steps * ship.decision_interval / (time.perf_counter() - start)


def replicate_runs(steps: int, together: bool, **overrides) -> tuple[float, list[dqn.TrainResult]]:
    """Aggregate simulator steps per second of three replicates (:data:`REPLICATE_SEEDS`), trained as one
    ensemble (``together``) or one after the other, and their results (``overrides``: of the DQN settings)."""
    ship = task.ShipTask()
    table = groundtruth.reward_vector()
    sampler = training_situations.encounter_sampler(None, ship.max_vessels)
    envs = [task.ship_env(table, sampler, ship, n_slots=ship.max_vessels) for _ in REPLICATE_SEEDS]
    prof = config.Profile(name="bench", dqn_steps=steps)
    configs = [task.dqn_config(prof, ship, seed=s, learning_starts=0, **overrides) for s in REPLICATE_SEEDS]
    start = time.perf_counter()
    if together:
        results = ensemble.train(envs, configs, progress=False)
    else:
        results = [dqn.train(env, c, progress=False) for env, c in zip(envs, configs)]
    seconds = time.perf_counter() - start
    return len(configs) * configs[0].total_steps * ship.decision_interval / seconds, results


def curves_side_by_side(alone: list[dqn.TrainResult], together: list[dqn.TrainResult]) -> None:
    """Each replicate's success rate over training, one by one and in the ensemble, and whether every
    weight, curve and loss is the same bit for bit."""
    for seed, a, b in zip(REPLICATE_SEEDS, alone, together):
        ca, cb = learning_curve(a.episodes, n_bins=5), learning_curve(b.episodes, n_bins=5)
        x, y = dqn.to_arrays(a), dqn.to_arrays(b)
        same = x.keys() == y.keys() and all(np.array_equal(x[k], y[k]) for k in x)
        print(f"  seed {seed}: success by fifth of training, alone {np.round(ca['success'].to_numpy(), 2)} | "
              f"ensemble {np.round(cb['success'].to_numpy(), 2)}; {len(x)} arrays "
              f"{'identical bit for bit' if same else 'DIFFER'}")


def vmap_update(nets: list[dqn.QNetwork], cfg: dqn.DQNConfig):
    """A gradient step of ``nets`` batched the ``torch.func`` way: ``stack_module_state``, ``vmap`` of
    ``functional_call``, torch's Adam and clipping on the stacked parameters (a reference for speed only)."""
    params, buffers = torch.func.stack_module_state(nets)
    target = {k: v.detach().clone() for k, v in params.items()}
    base = copy.deepcopy(nets[0]).to("meta")
    q = torch.vmap(lambda p, b, x: torch.func.functional_call(base, (p, b), (x,)))
    opt = torch.optim.Adam(params.values(), lr=cfg.learning_rate, foreach=True)

    def update(batch):
        obs, actions, rewards, next_obs, terminal, discount = batch
        with torch.no_grad():
            best = q(params, buffers, next_obs).argmax(dim=2, keepdim=True)
            next_value = q(target, buffers, next_obs).gather(2, best).squeeze(2)
            next_value = torch.where(terminal > 0, torch.full_like(next_value, cfg.terminal_value), next_value)
            td_target = rewards + discount * next_value
        values = q(params, buffers, obs).gather(2, actions.unsqueeze(2)).squeeze(2)
        loss = F.smooth_l1_loss(values, td_target, reduction="none").mean(1).sum()
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(params.values(), cfg.max_grad_norm, foreach=True)  # (one norm for all)
        opt.step()
    return update


def update_comparison(ship: task.ShipTask, n: int = 100, rounds: int = 5) -> dict[str, float]:
    """Median seconds of one gradient step of three members: the ensemble's (batched products), the
    ``torch.func`` way (:func:`vmap_update`) and three single learners' steps, measured alternately."""
    cfg = task.dqn_config(config.profile("full"), ship)
    torch.set_num_threads(cfg.torch_threads)
    g = torch.Generator().manual_seed(0)
    m, M = cfg.batch_size, len(REPLICATE_SEEDS)
    stacked = (torch.rand(M, m, 4, generator=g), torch.randint(0, 3, (M, m), generator=g),
               torch.rand(M, m, generator=g), torch.rand(M, m, 4, generator=g), torch.zeros(M, m),
               torch.full((M, m), cfg.gamma))
    nets = [dqn.QNetwork(4, 3, cfg.hidden, world.OBSERVATION_LOW, world.OBSERVATION_HIGH) for _ in range(M)]
    q = ensemble.Ensemble(nets)
    adam = ensemble.StackedAdam(q.flat, cfg.learning_rate)
    singles = [(net, copy.deepcopy(net), torch.optim.Adam(net.parameters(), lr=cfg.learning_rate, foreach=True))
               for net in copy.deepcopy(nets)]
    vmapped = vmap_update(copy.deepcopy(nets), cfg)
    ways = {"ensemble (batched products)": lambda: ensemble.td_update(q, adam, stacked, list(range(M)), cfg),
            "torch.func (stack_module_state + vmap)": lambda: vmapped(stacked),
            "three single learners": lambda: [dqn.td_update(*s, tuple(x[i] for x in stacked), cfg)
                                              for i, s in enumerate(singles)]}
    times: dict[str, list[float]] = {k: [] for k in ways}
    for r in range(rounds + 1):
        for name, f in ways.items():
            start = time.perf_counter()
            for _ in range(n if r else 10):
                f()
            if r:  # the first round warms up
                times[name].append((time.perf_counter() - start) / n)
    return {k: statistics.median(v) for k, v in times.items()}


def batched_rate(compiled: bool, steps: int, n_envs: int = 32) -> float:
    """Raw simulator steps per second of the batched environment (random actions, no learning)."""
    rng = np.random.default_rng(0)
    venv = vecenv.ShipVecEnv(n_envs, training_situations.encounter_sampler(None, 3), n_slots=3, compiled=compiled)
    venv.reset(seed=0)
    n = steps // n_envs
    start = time.perf_counter()
    for _ in range(n):
        venv.step(rng.integers(0, 3, n_envs))
    return n * n_envs / (time.perf_counter() - start)


def gym_rate(compiled: bool, steps: int) -> float:
    """Steps per second of ``gym.make(ENV_ID)`` (wrappers included) with random actions."""
    rng = np.random.default_rng(0)
    env = gym.make(shipstudy.ENV_ID, compiled=compiled)
    env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(steps):
        _, _, term, trunc, _ = env.step(int(rng.integers(0, 3)))
        if term or trunc:
            env.reset()
    return steps / (time.perf_counter() - start)


def update_seconds(ship: task.ShipTask, n: int = 300) -> float:
    """Seconds of one gradient step of the ship DQN (its batch size and network, one torch thread)."""
    cfg = task.dqn_config(config.profile("full"), ship)
    torch.set_num_threads(cfg.torch_threads)
    q = dqn.QNetwork(4, 3, cfg.hidden, world.OBSERVATION_LOW, world.OBSERVATION_HIGH)
    target = copy.deepcopy(q)
    opt = torch.optim.Adam(q.parameters(), lr=cfg.learning_rate, foreach=True)
    g = torch.Generator().manual_seed(0)
    m = cfg.batch_size
    batch = (torch.rand(m, 4, generator=g), torch.randint(0, 3, (m,), generator=g), torch.rand(m, generator=g),
             torch.rand(m, 4, generator=g), torch.zeros(m), torch.full((m,), cfg.gamma))
    for _ in range(20):
        dqn.td_update(q, target, opt, batch, cfg)
    start = time.perf_counter()
    for _ in range(n):
        dqn.td_update(q, target, opt, batch, cfg)
    return (time.perf_counter() - start) / n


def median_line(label: str, values: list[float], unit: str = "steps/s") -> float:
    m = statistics.median(values)
    print(f"{label}: {m:,.0f} {unit} (median of {len(values)}: {', '.join(f'{x:,.0f}' for x in values)})")
    return m


def replicates(ship: task.ShipTask) -> dict[str, float]:
    """The three replicates as one ensemble against one by one (rates, curves, gradient steps); the figures."""
    cfg = task.dqn_config(config.profile("full"), ship)
    per_step = 1.0 / (cfg.train_frequency * ship.decision_interval)  # gradient steps per simulator step
    print("\n-- three replicates (seeds 0, 1, 2): one ensemble against one by one, alternately")
    alone_rates, together_rates = [], []
    for _ in range(REPEATS):
        rate, alone = replicate_runs(BATCHED_STEPS, together=False)
        alone_rates.append(rate)
        rate, together = replicate_runs(BATCHED_STEPS, together=True)
        together_rates.append(rate)
    ra = median_line("three one by one, aggregate   ", alone_rates)
    re = median_line("three as one ensemble, aggregate", together_rates)
    print(f"ensemble / one by one: {re / ra:.2f}x; floor {FLOOR_REPLICATES:,} (three replicates): "
          f"{'met' if re >= FLOOR_REPLICATES else 'NOT met'}")
    curves_side_by_side(alone, together)
    steps = update_comparison(ship)
    single = steps["three single learners"]
    for name, sec in steps.items():
        print(f"  one gradient step of three members, {name}: {sec * 1e3:.2f} ms ({single / sec:.2f}x of three single)")
    best = steps["ensemble (batched products)"] / len(REPLICATE_SEEDS)
    print(f"the ensemble's learner alone bounds three replicates at {1.0 / (best * per_step):,.0f} steps/s in all")
    print("at half the gradient steps (one per 4 decisions, agents/replay_ratio.py's candidate), alternately:")
    halves = [(replicate_runs(BATCHED_STEPS, False, train_frequency=4)[0],
               replicate_runs(BATCHED_STEPS, True, train_frequency=4)[0]) for _ in range(REPEATS)]
    ha = median_line("  three one by one, aggregate   ", [a for a, _ in halves])
    he = median_line("  three as one ensemble, aggregate", [b for _, b in halves])
    print(f"  ensemble / one by one: {he / ha:.2f}x; floor {FLOOR_REPLICATES:,}: "
          f"{'met' if he >= FLOOR_REPLICATES else 'NOT met'}")
    return {"alone": ra, "together": re, "half alone": ha, "half together": he,
            "step ensemble": steps["ensemble (batched products)"], "step single": single,
            "step vmap": steps["torch.func (stack_module_state + vmap)"], "bound": 1.0 / (best * per_step)}


def main() -> None:
    record = Record("dqn", "DQN training and stepping")
    print(f"load average (1, 5, 15 min): {os.getloadavg()}, cpus: {os.cpu_count()}")
    ship = task.ShipTask()
    dqn.train(corridor.Corridor(n_envs=2), dqn.DQNConfig(total_steps=8, n_envs=2), progress=False)  # warm-up
    batched_rate(True, 640), gym_rate(True, 200)  # warm-up (numba's cache)

    print("\n-- stepping only, random actions")
    vb = median_line("batched env (32), compiled", [batched_rate(True, RAW_STEPS) for _ in range(REPEATS)])
    vn = median_line("batched env (32), NumPy   ", [batched_rate(False, RAW_STEPS // 5) for _ in range(REPEATS)])
    gb = median_line("gym.make env, compiled    ", [gym_rate(True, RAW_STEPS // 2) for _ in range(REPEATS)])
    gn = median_line("gym.make env, NumPy       ", [gym_rate(False, RAW_STEPS // 10) for _ in range(REPEATS)])
    print(f"compiled / NumPy: batched {vb / vn:.1f}x, gym {gb / gn:.1f}x; "
          f"gym env floor {FLOOR_GYM:,}: {'met' if gb >= FLOOR_GYM else 'NOT met'}")

    print("\n-- DQN training (ground-truth reward, random encounters)")
    tc = median_line(f"{ship.n_envs} envs, compiled world", [training_rate(ship.n_envs, BATCHED_STEPS, s)
                                                           for s in range(REPEATS)])
    tn = median_line(f"{ship.n_envs} envs, NumPy world   ", [training_rate(ship.n_envs, BATCHED_STEPS, s, False)
                                                           for s in range(REPEATS)])
    t1 = median_line("1 env, compiled world    ", [training_rate(1, SINGLE_STEPS, s) for s in range(REPEATS)])
    print(f"compiled / NumPy: {tc / tn:.2f}x; batched / single: {tc / t1:.1f}x; "
          f"floor {FLOOR_TRAINING:,}: {'met' if tc >= FLOOR_TRAINING else 'NOT met'}")

    cfg = task.dqn_config(config.profile("full"), ship)
    per_step = 1.0 / (cfg.train_frequency * ship.decision_interval)  # gradient steps per simulator step
    u = statistics.median(update_seconds(ship) for _ in range(REPEATS))
    bound = 1.0 / (u * per_step + 1.0 / vb)
    print(f"\n-- the learner: one gradient step (batch {cfg.batch_size}, hidden {cfg.hidden}) takes {u * 1e3:.2f} ms; "
          f"at {per_step:.2f} gradient steps per simulator step (one per {cfg.train_frequency} decisions of "
          f"{ship.decision_interval} s) training cannot pass {bound:,.0f} steps/s with this learner, "
          f"{1.0 / (u * per_step):,.0f} with an infinitely fast simulator")
    reps = replicates(ship)
    record.row("batched training env, 32 envs, random actions", f"{num(vb)} steps/s",
               f"the NumPy world: {num(vn)}", f"{vb / vn:.1f}×")
    record.row("gymnasium env, `gym.make`, one env, random actions", f"{num(gb)} steps/s",
               f"the NumPy world: {num(gn)}", f"{gb / gn:.1f}×", verdict(gb, FLOOR_GYM))
    record.row(f"DQN training, ship task, {ship.n_envs} envs", f"{num(tc)} steps/s",
               f"the NumPy world (same learner): {num(tn)}; one env: {num(t1)}", f"{tc / tn:.2f}×; {tc / t1:.1f}×",
               verdict(tc, FLOOR_TRAINING))
    record.row(f"one DQN gradient step (batch {cfg.batch_size}, {' × '.join(map(str, cfg.hidden))})",
               f"{u * 1e3:.2f} ms: training bound {num(bound)} steps/s", "", "", "")
    record.row("three replicates trained as one ensemble (aggregate)", f"{num(reps['together'])} steps/s",
               f"the three one by one: {num(reps['alone'])}", f"{reps['together'] / reps['alone']:.2f}×",
               verdict(reps["together"], FLOOR_REPLICATES))
    record.row("the same at half the gradient steps", f"{num(reps['half together'])} steps/s",
               f"one by one: {num(reps['half alone'])}", f"{reps['half together'] / reps['half alone']:.2f}×",
               verdict(reps["half together"], FLOOR_REPLICATES))
    record.row("the ensemble's gradient step of three members", f"{reps['step ensemble'] * 1e3:.2f} ms: "
               f"learner bound {num(reps['bound'])} steps/s",
               f"three single steps: {reps['step single'] * 1e3:.2f} ms; "
               f"`torch.func` `vmap`: {reps['step vmap'] * 1e3:.2f} ms",
               f"{reps['step single'] / reps['step ensemble']:.2f}×; {reps['step vmap'] / reps['step ensemble']:.2f}×")
    record.write()
    for name in ("full", "quick"):
        prof = config.profile(name)
        print(f"profile {name}: dqn_steps = {prof.dqn_steps:,} -> about {prof.dqn_steps / tc / 60:.1f} min "
              f"of irl-dqn training at this rate")


if __name__ == "__main__":
    if sys.argv[1:] == ["replicates"]:  # that section alone
        replicates(task.ShipTask())
    else:
        main()
