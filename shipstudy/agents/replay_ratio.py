"""The replay ratio as a measured choice: the ship DQN's gradient steps per simulator step, batch and width
(thesis §4.1.2, §4.2.3).

The thesis trains its DQN with keras-rl and gives none of its settings (§4.1.2). The study's
(:func:`shipstudy.agents.task.dqn_config`: one gradient step of 256 transitions per two decisions of
5 s, two hidden layers of 128) were set before the learner was what bounds a training's time: at
0.1 gradient steps per simulator second, the learner, not the simulator, sets the pace. Fewer,
smaller or narrower steps train faster; whether they learn as well is measured here, never assumed.

:func:`compare` trains the ``irl-dqn`` (the selected learned reward, the profile's task and
situations; :mod:`shipstudy.agents.task`) under every candidate of :data:`CANDIDATES`, on the seeds of
the study's replicates, at one budget, and records each training's validation curve against its
training time (validation itself left out of the time). Each kept network is then scored on
held-out situations drawn like the training ones from :data:`SELECTION_SEED`, apart from the
training, validation and reported (``EVAL_SEED``) episodes. The hidden intent
(:mod:`shipstudy.school.groundtruth`) is never read: the reward is the learned one and the score is
the share of episodes that arrive without collision or leaving the channel. :func:`select` takes the
fastest candidate (by CPU time) whose held-out success is within one standard error of the best.
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from shipstudy import config, states
from shipstudy.agents import agent_rewards, dqn, registry, task, training_situations

CANDIDATES = {
    "default": {},
    "1 step / 4 decisions": {"train_frequency": 4},
    "1 step / 8 decisions": {"train_frequency": 8},
    "batch 128": {"batch_size": 128},
    "2 x 64": {"hidden": (64, 64)},
}
"""The settings compared, as overrides of :func:`shipstudy.agents.task.dqn_config` (``default``: none): one
factor at a time around the study's defaults (one gradient step per 2 decisions, batch 256, 2 x 128)."""
SELECTION_SEED = 2_024_003
"""Seed of the held-out situations the candidates are chosen on (drawn like the training episodes, from
other generators than training, validation and the reported encounters)."""


@dataclass
class _Clock:
    """A ``validate`` function that also records, at each call, the training time so far, wall-clock and
    this process's CPU time (validation left out of both)."""

    validate: object
    start: tuple = field(default_factory=lambda: (time.perf_counter(), time.process_time()))
    validating: tuple = (0.0, 0.0)
    rows: list = field(default_factory=list)

    def __call__(self, net) -> float:
        now = (time.perf_counter(), time.process_time())
        score = self.validate(net)
        spent = [a - b - c for a, b, c in zip(now, self.start, self.validating)]
        self.rows.append((*spent, score))
        self.validating = tuple(v + t - n for v, t, n in zip(self.validating, (time.perf_counter(),
                                                                                time.process_time()), now))
        return score


@functools.lru_cache(maxsize=None)
def _warm_up() -> None:
    """A few steps of a ship DQN's training, once per process, so that the first timed run does not
    pay for loading the compiled world and torch's first calls."""
    ship = task.ShipTask(n_envs=4)
    env = task.ship_env(np.arange(states.N_STATES, dtype=float), training_situations.encounter_sampler(1), ship)
    dqn.train(env, task.dqn_config(config.Profile(name="warm-up", dqn_steps=400), ship, learning_starts=0,
                                   batch_size=8), progress=False, validate=lambda net: 0.0)


def _train(job: tuple) -> dict:
    """One candidate on one seed: its validation curve, training time and held-out outcome."""
    name, overrides, replicate, table, prof, steps, episodes = job
    _warm_up()
    ship = task.ship_task(prof)
    sampler, n_slots = task.training_sampler(prof, ship, task.situations_parameters(prof, ship), progress=False)
    make = task.ship_env_maker(table, ship)
    seed = task.training_seed(prof) + registry.REPLICATE_SEED_STEP * replicate  # the study's replicate seeds
    cfg = task.dqn_config(prof, ship, steps, seed, **overrides)
    clock = _Clock(task.validator(make, sampler, n_slots, prof))
    result = dqn.train(make(ship.n_envs, sampler, n_slots), cfg, progress=False, validate=clock)
    held = dqn.evaluate(result.q_network.greedy, make(episodes, sampler, n_slots), SELECTION_SEED)
    completed = held["success"] & ~held["left_channel"]
    updates_per_second = 1.0 / (cfg.train_frequency * ship.decision_interval)
    return {"candidate": name, "replicate": replicate, "seed": seed, "train_frequency": cfg.train_frequency,
            "batch_size": cfg.batch_size, "hidden": "x".join(map(str, cfg.hidden)),
            "gradient steps per simulator step": updates_per_second,
            "gradient steps": cfg.total_steps // cfg.train_frequency,  # the budget's (learning starts a little later)
            "training [s]": clock.rows[-1][0], "training CPU [s]": clock.rows[-1][1],
            "validation success (kept)": float(np.max(result.validation["score"])),
            "held-out success": float(completed.mean()), "held-out collision": float(held["collided"].mean()),
            "held-out left channel": float(held["left_channel"].mean()), "episodes": int(episodes),
            "curve": [(s, *row) for s, row in zip(result.validation["step"], clock.rows)]}


def compare(prof: config.Profile | None = None, steps: int | None = None, replicates: int = 2,
            candidates: dict | None = None, episodes: int | None = None, workers: int = 1,
            progress: bool = True) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Train the ``irl-dqn`` under every candidate setting and score each on held-out situations.

    Args:
        prof: the profile (its reward, task, situations and validation episodes; None: ``$PROFILE``).
        steps: the training budget of every run [simulator seconds] (default ``prof.dqn_steps``).
        replicates: seeds per candidate (the study's replicate seeds, 0 first).
        candidates: ``{name: overrides of task.dqn_config}`` (default :data:`CANDIDATES`).
        episodes: held-out situations per run (default ``prof.dqn_validation_episodes``).
        workers: trainings at once (:func:`shipstudy.parallel.map_tasks`); each is timed in its own process.

    Returns:
        ``(runs, curves)``: one row per (candidate, replicate) with its settings, gradient steps,
        training time, wall-clock and CPU (validation left out), best validation success and
        held-out success, collision and channel exit rates; and the validation curves, one row per
        (candidate, replicate, validation) with ``step`` [simulator seconds], ``training [s]``,
        ``training CPU [s]`` and ``validation success``.
    """
    from shipstudy import parallel

    prof = prof or config.profile()
    table, _ = agent_rewards.learned_reward(prof)
    task.channel_source(prof)  # made here, before any worker reads it
    episodes = int(episodes or prof.dqn_validation_episodes)
    jobs = [(name, overrides, r, table, prof, steps, episodes)
            for name, overrides in (candidates or CANDIDATES).items() for r in range(replicates)]
    out = parallel.map_tasks(_train, jobs, workers, desc="replay-ratio runs", progress=progress,
                             label=lambda job: f"{job[0]} (replicate {job[2]})")
    curves = pd.DataFrame([{"candidate": o["candidate"], "replicate": o["replicate"], "step": s,
                            "training [s]": t, "training CPU [s]": cpu, "validation success": v}
                           for o in out for s, t, cpu, v in o["curve"]])
    return pd.DataFrame([{k: v for k, v in o.items() if k != "curve"} for o in out]), curves


def summary(runs: pd.DataFrame) -> pd.DataFrame:
    """Mean (and spread over seeds) per candidate of :func:`compare`'s runs, the :func:`select`-ed one marked."""
    settings = ["train_frequency", "batch_size", "hidden", "gradient steps per simulator step", "gradient steps"]
    rates = ["training [s]", "training CPU [s]", "validation success (kept)", "held-out success",
             "held-out collision", "held-out left channel"]
    g = runs.groupby("candidate", sort=False)
    out = g[settings].first().join(g[rates].mean())
    out["held-out success (sd)"] = g["held-out success"].std(ddof=0)
    out["held-out episodes"] = g["episodes"].sum()
    out["chosen"] = out.index == select(runs)
    return out


def select(runs: pd.DataFrame) -> str:
    """The fastest candidate (by training CPU time, which another job on the machine does not stretch as
    it stretches the wall-clock time) whose mean held-out success is within one standard error of the
    best's (the binomial error over all the best candidate's held-out episodes, seeds pooled)."""
    g = runs.groupby("candidate", sort=False)
    success, seconds, n = g["held-out success"].mean(), g["training CPU [s]"].mean(), g["episodes"].sum()
    best = success.idxmax()
    p = success[best]
    error = np.sqrt(max(p * (1.0 - p), 1e-12) / n[best])
    return str(seconds[success >= p - error].idxmin())


def reading(runs: pd.DataFrame) -> str:
    """A few sentences on :func:`compare`'s runs, written from them: which setting :func:`select` takes,
    its held-out success and training time against the default's."""
    table = summary(runs)
    chosen = table.index[table["chosen"]][0]
    c = table.loc[chosen]
    text = (f"Chosen: **{chosen}** ({c['gradient steps per simulator step']:.3g} gradient steps per simulator "
            f"second, batch {c['batch_size']}, layers {c['hidden']}): held-out success {c['held-out success']:.3f} "
            f"(sd {c['held-out success (sd)']:.3f} over {runs['replicate'].nunique()} seeds, "
            f"{int(c['held-out episodes'])} situations), {int(c['gradient steps']):,} gradient steps, training "
            f"{c['training CPU [s]']:.0f} s of CPU.")
    if "default" in table.index and chosen != "default":
        d = table.loc["default"]
        text += (f" The default: {d['held-out success']:.3f} (sd {d['held-out success (sd)']:.3f}), "
                 f"{int(d['gradient steps']):,} gradient steps, {d['training CPU [s]']:.0f} s of CPU, "
                 f"{d['training CPU [s]'] / c['training CPU [s]']:.1f} times as long.")
    elif chosen == "default":
        text += " No other setting is as good within one standard error and faster."
    return text
