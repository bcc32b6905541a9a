"""Benchmark: DQN training throughput, batched environments against a single one, in one run.

Prints simulator steps per second of :func:`shipstudy.agents.dqn.train` on the ship task
(:func:`shipstudy.agents.task.ship_env`, ground-truth reward, random encounters) with the task's
``n_envs`` environments stepped as one batch and with one environment, the same hyper-parameters
otherwise (the same gradient steps per transition), medians of a few repeats; also the raw stepping
rate of the batched environment against the gymnasium environment (no learning), and the time the
full profile's budget would take at the measured rate. Run: ``.venv/bin/python benchmarks/dqn.py``.
"""

from __future__ import annotations

import os
import statistics
import time

import gymnasium as gym
import numpy as np

import shipstudy
from shipstudy import config
from shipstudy.agents import corridor, dqn, task, vecenv
from shipstudy.school import groundtruth

REPEATS = 3
BATCHED_STEPS = 40_000
"""Simulator steps per batched training run."""
SINGLE_STEPS = 4_000
"""Simulator steps per single-environment training run."""
RAW_STEPS = 3_000
"""Simulator steps of the stepping-only comparison."""


def training_rate(n_envs: int, steps: int, seed: int) -> float:
    """Simulator steps per second of one short DQN training run with ``n_envs`` environments."""
    ship = task.ShipTask(n_envs=n_envs)
    table = groundtruth.reward_vector()
    env = task.ship_env(table, vecenv.encounter_sampler(None, ship.max_vessels), ship, n_slots=ship.max_vessels)
    prof = config.Profile(name="bench", dqn_steps=steps)
    cfg = task.dqn_config(prof, ship, seed=seed, learning_starts=0)
    start = time.perf_counter()
    dqn.train(env, cfg, progress=False)
    return cfg.total_steps * ship.decision_interval / (time.perf_counter() - start)


def stepping_rates(n_envs: int) -> tuple[float, float]:
    """Raw simulator steps per second (random actions, no learning): batched env, gymnasium env."""
    rng = np.random.default_rng(0)
    venv = vecenv.ShipVecEnv(n_envs, vecenv.encounter_sampler(None, 3), n_slots=3)
    venv.reset(seed=0)
    n = RAW_STEPS // n_envs
    start = time.perf_counter()
    for _ in range(n):
        venv.step(rng.integers(0, 3, n_envs))
    batched = n * n_envs / (time.perf_counter() - start)
    env = gym.make(shipstudy.ENV_ID).unwrapped
    env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(RAW_STEPS):
        _, _, term, trunc, _ = env.step(int(rng.integers(0, 3)))
        if term or trunc:
            env.reset()
    return batched, RAW_STEPS / (time.perf_counter() - start)


def main() -> None:
    print(f"load average (1, 5, 15 min): {os.getloadavg()}, cpus: {os.cpu_count()}")
    ship = task.ShipTask()
    dqn.train(corridor.Corridor(n_envs=2), dqn.DQNConfig(total_steps=8, n_envs=2), progress=False)  # warm-up (imports)
    batched = [training_rate(ship.n_envs, BATCHED_STEPS, seed) for seed in range(REPEATS)]
    single = [training_rate(1, SINGLE_STEPS, seed) for seed in range(REPEATS)]
    b, s = statistics.median(batched), statistics.median(single)
    print(f"DQN training, {ship.n_envs} environments as one batch: {b:,.0f} simulator steps/s "
          f"(median of {REPEATS}: {', '.join(f'{x:,.0f}' for x in batched)})")
    print(f"DQN training, one environment:            {s:,.0f} simulator steps/s "
          f"(median of {REPEATS}: {', '.join(f'{x:,.0f}' for x in single)})")
    print(f"batched / single: {b / s:.1f}x   (decision every {ship.decision_interval} s: one learner step = "
          f"{ship.decision_interval} simulator steps)")
    raw = [stepping_rates(ship.n_envs) for _ in range(REPEATS)]
    rb, rg = statistics.median(r[0] for r in raw), statistics.median(r[1] for r in raw)
    print(f"stepping only (no learning): batched env {rb:,.0f} steps/s, gymnasium env {rg:,.0f} steps/s, "
          f"{rb / rg:.1f}x")
    for name in ("full", "quick"):
        prof = config.profile(name)
        print(f"profile {name}: dqn_steps = {prof.dqn_steps:,} -> about {prof.dqn_steps / b / 60:.1f} min "
              f"of irl-dqn training at this rate")


if __name__ == "__main__":
    main()
