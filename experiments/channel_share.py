"""Experiment: the share of channel situations in the ship DQNs' training episodes (README row 30).

The study's ship DQNs train on a mixture of channel situations taken from the kept *training* runs and
random open-water encounters (:func:`shipstudy.agents.task.training_sampler`); the share of channel
situations is :attr:`shipstudy.config.Profile.channel_share`. This script makes that choice again from
a fresh clone, on episode outcomes alone:

1. for each share asked (default 0.3, 0.5, 0.7), ``irl-dqn`` (the reward chosen on the held-out runs,
   :mod:`shipstudy.agents.selection`) is trained ``prof.dqn_replicates`` times on the study's replicate
   seeds, under the profile with that share (and, with ``--steps``, that training budget). Each share
   is a variant profile ``NAME-nav-shareNN`` (``-sSTEPS`` with a budget): its own folder for the
   agents, while the school, demonstrations, ``P`` and rewards, whose parameters do not depend on the
   share, are those of the base profile (:func:`shipstudy.config.variant_paths` finds them; the school's
   folder is the base profile's, ``$SHIPSTUDY_RAW``). A training whose parameters and code equal one
   beside it (at the base profile's own share, the study's trainings) is copied, not trained again
   (:func:`reuse_twins`); the shares train side by side, one per worker;
2. every training is sailed, greedily, on held-out sets drawn from
   :data:`shipstudy.agents.replay_ratio.SELECTION_SEED`, apart from the training, validation and
   reported episodes: the **held-out runs'** channel situations (never trained on) on legs of 2-5 km
   and of 15-30 km, and open-water encounters with 1, 2 and 3 converging ships;
3. :func:`choose` takes the share with the highest mean success over its trainings on the channel
   legs (both lengths pooled); ties go to the smaller spread between trainings.

Success is arrival without collision and without leaving the channel. The hidden intent
(:mod:`shipstudy.school.groundtruth`) is never read. The record, with every training's rates, the
parameters and the code, is written to ``experiments/results/channel_share-PROFILE.json``.

It is a script, not a stage of the study: no artifact or notebook depends on it, and it computes with
the stages' public functions only.

Run: ``.venv/bin/python experiments/channel_share.py`` (full profile: at the profile's own share the
study's trainings are reused, every other share trains ``dqn_replicates`` more); ``--profile quick
--episodes 16`` for a small trial; ``--help`` for the rest.
"""

from __future__ import annotations

import shipstudy  # noqa: F401  (first: shipstudy.determinism sets the CPU arithmetic before torch loads)

# isort: split
import argparse
import contextlib
import json
import os
import subprocess
import sys
from dataclasses import replace
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pandas as pd

from shipstudy import artifacts, config, parallel
from shipstudy.agents import agent_rewards, dqn, registry, replay_ratio, task, training_situations
from shipstudy.errors import InputError
from shipstudy.threads import torch_threads

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
"""Where the records are written."""
SHARES = (0.3, 0.5, 0.7)
"""The shares compared by default."""
AGENT = "irl-dqn"
"""The agent trained at each share (the study's learned agent)."""
LEGS = {"channel 2-5 km": (2_000.0, 5_000.0), "channel 15-30 km": (15_000.0, 30_000.0)}
"""The channel legs sailed from the held-out runs: where the destination lies along the run's track [m]."""
ENCOUNTER_SHIPS = (1, 2, 3)
"""The open-water encounters sailed: number of converging ships."""


def variant(prof: config.Profile, share: float, steps: int | None = None) -> config.Profile:
    """``prof`` with ``channel_share = share`` (and ``dqn_steps = steps``), in its own agents' folder.

    The folder is named ``NAME-nav-shareNN`` with the navigation variants' tag
    (:data:`shipstudy.config.NAVIGATION_TAG`) so that :func:`shipstudy.config.variant_paths` finds the base
    profile's artifacts beside it; like a navigation variant it takes its base profile's reward selection.
    """
    name = f"{prof.name}{config.NAVIGATION_TAG}share{round(100 * share)}" + (f"-s{int(steps)}" if steps else "")
    return replace(prof, name=name, channel_share=float(share), dqn_steps=int(steps or prof.dqn_steps),
                   reward_selection=prof.reward_selection or prof.name)


def check_arguments(shares, steps: int | None) -> list[float]:
    """The shares as floats; :class:`~shipstudy.errors.InputError` for a share outside [0, 1], one that is not
    a whole per cent (it names its folder), a share given twice, or a budget that is not positive."""
    shares = [float(s) for s in shares]
    for s in shares:
        if not 0.0 <= s <= 1.0 or abs(100 * s - round(100 * s)) > 1e-9:
            raise InputError(f"--shares: {s} is not a share between 0 and 1 in whole per cent")
    if len({round(100 * s) for s in shares}) != len(shares):
        raise InputError(f"--shares: a share is given twice ({shares})")
    if steps is not None and int(steps) <= 0:
        raise InputError(f"--steps: a training budget must be positive, not {steps}")
    return shares


@contextlib.contextmanager
def base_school(prof: config.Profile):
    """Within the block every profile reads ``prof``'s school (``$SHIPSTUDY_RAW``, which the Dask workers
    are sent too): a share does not change the school. The caller's value is given back after it, and a
    kept local cluster, whose workers would keep the value, is closed."""
    before = os.environ.get("SHIPSTUDY_RAW")
    os.environ["SHIPSTUDY_RAW"] = str(config.raw_dir(prof))
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("SHIPSTUDY_RAW", None)
        else:
            os.environ["SHIPSTUDY_RAW"] = before
        parallel.close_local_cluster()


def held_out_source(prof: config.Profile) -> dict | None:
    """:func:`shipstudy.agents.task.channel_source` for the held-out runs (None without the school)."""
    from shipstudy.demos import demonstrations

    train = task.channel_source(prof)
    if train is None:
        return None
    demos, _ = demonstrations.load_or_build(prof)
    held = np.asarray(demos["held_out"], bool)
    return {**train, "runs": sorted(set(np.asarray(demos["run_ids"])[held].tolist()))}


def held_out_sets(prof: config.Profile, source: dict | None) -> dict:
    """The situations every training is sailed on.

    Args:
        prof: the profile whose school the channel situations are read from.
        source: :func:`held_out_source`'s runs (None: no channel legs).

    Returns:
        ``{set name: (sampler, n_slots)}``: the channel legs of :data:`LEGS` (when ``source`` is given) and
        the open-water encounters of :data:`ENCOUNTER_SHIPS`, each with the most other ships it gives.
    """
    sets = {}
    if source is not None:
        channel = task.channel_situations(prof, source, progress=False)
        for name, distances in LEGS.items():
            sets[name] = (replace(channel, distance_range=distances), channel.max_vessels)
    for n in ENCOUNTER_SHIPS:
        sets[f"{n} ship{'s' if n > 1 else ''}"] = (training_situations.encounter_sampler(n, n), n)
    return sets


def reuse_twins(prof: config.Profile) -> int:
    """Copy into ``prof``'s folder every training of :data:`AGENT` that a profile beside it (the base one, or
    another share) made with the same parameters and code (at the base profile's own share, the study's
    trainings), so that :func:`shipstudy.agents.registry.build_all`, which trains the missing replicates as
    one ensemble, trains only what is new. Returns how many were copied."""
    copied = 0
    for r in range(prof.dqn_replicates):
        path, params = registry.artifact_path(AGENT, prof, r), registry.artifact_params(AGENT, prof, replicate=r)
        twin = None if artifacts.is_fresh(path, params) else next(
            (t for t in config.variant_paths(path) if artifacts.is_fresh(t, params)), None)
        if twin is not None:
            artifacts.copy(twin, path)
            copied += 1
    return copied


def _train(prof: config.Profile) -> None:
    """One share's missing trainings (a task: in a worker, one share per core)."""
    registry.build_all([AGENT], prof, workers=1, progress=False, replicates=True)


def score(job: tuple) -> list[dict]:
    """One training sailed on every held-out set: ``job = (share, replicate, prof, q_network, reward, sets,
    episodes)`` (``reward``: the agent's, for the environment's returns only)."""
    share, replicate, prof, q_network, reward, sets, episodes = job
    make = task.ship_env_maker(reward, task.ship_task(prof))
    rows = []
    with torch_threads(1):  # a small network on small batches: one thread is fastest
        outs = {name: dqn.evaluate(q_network.greedy, make(episodes, sampler, n_slots), replay_ratio.SELECTION_SEED)
                for name, (sampler, n_slots) in sets.items()}
    for name, out in outs.items():
        rows.append({"share": share, "replicate": replicate, "set": name, "episodes": int(episodes),
                     "success": float((out["success"] & ~out["left_channel"]).mean()),
                     "collided": float(out["collided"].mean()), "left channel": float(out["left_channel"].mean()),
                     "timed out": float(out["truncated"].mean())})
    return rows


def run(prof: config.Profile, shares=SHARES, steps: int | None = None, episodes: int = 128, workers: int = 1,
        progress: bool = True) -> pd.DataFrame:
    """Train :data:`AGENT` at every share and sail each training on :func:`held_out_sets`.

    Args:
        prof: the base profile (its school, demonstrations, ``P``, rewards and reward selection).
        shares: the shares of channel situations compared.
        steps: the training budget of every training [simulator seconds] (default ``prof.dqn_steps``).
        episodes: episodes per held-out set and training.
        workers: trainings (one share each) and sailings at once (:func:`shipstudy.parallel.map_tasks`).

    Returns:
        One row per (share, training, set): ``share``, ``replicate``, ``set``, ``episodes`` and the rates
        ``success`` (arrived without collision or leaving the channel), ``collided``, ``left channel``,
        ``timed out``.

    Raises:
        InputError: for arguments :func:`check_arguments` refuses, or when there are no held-out channel
            situations to choose on (no school).
    """
    shares = check_arguments(shares, steps)
    with base_school(prof):
        source = held_out_source(prof)
        if source is None or not source["runs"]:
            raise InputError(f"no held-out channel situations under profile {prof.name!r}: the school's runs "
                             "are needed to choose a channel share")
        sets = held_out_sets(prof, source)
        variants = {share: variant(prof, share, steps) for share in shares}
        for v in variants.values():  # the rewards, demonstrations and base trainings made or found here first
            reuse_twins(v)
        parallel.map_tasks(_train, list(variants.values()), workers, desc="shares trained", progress=progress,
                           label=lambda v: v.name)
        jobs = []
        for share, v in variants.items():
            reward, _ = agent_rewards.feature_reward(v)  # irl-dqn's (for the returns only)
            for r in range(v.dqn_replicates):
                arrays, _ = artifacts.load(registry.artifact_path(AGENT, v, r))  # fresh: just built or found
                jobs.append((share, r, v, dqn.q_network_from_arrays(arrays), reward, sets, episodes))
        out = parallel.map_tasks(score, jobs, workers, desc="trainings sailed", progress=progress,
                                 label=lambda job: f"share {job[0]} (training {job[1]})")
    return pd.DataFrame([row for rows in out for row in rows])


def summary(rows: pd.DataFrame) -> pd.DataFrame:
    """Success per share (rows) and set (columns): the mean over trainings and [their range], the chosen
    share marked."""
    g = rows.groupby(["share", "set"], sort=False)["success"]
    f = "{:.3f}".format
    cells = g.mean().map(f) + " [" + g.min().map(f) + "-" + g.max().map(f) + "]"
    table = cells.unstack("set")[list(dict.fromkeys(rows["set"]))]
    table["chosen"] = table.index == choose(rows)
    return table


def choose(rows: pd.DataFrame) -> float:
    """The share with the highest mean success over its trainings on the channel legs (both pooled);
    of equal means, the one whose trainings spread least."""
    channel = rows[rows["set"].isin(list(LEGS))]
    per_training = channel.groupby(["share", "replicate"])["success"].mean()
    by_share = per_training.groupby("share").agg(["mean", lambda s: s.max() - s.min()])
    by_share.columns = ["mean", "spread"]
    return float(by_share.sort_values(["mean", "spread"], ascending=[False, True]).index[0])


def _commit() -> dict:
    def git(*args):
        try:
            return subprocess.run(["git", *args], cwd=HERE.parent, capture_output=True, text=True,
                                  check=True).stdout.strip()
        except (OSError, subprocess.CalledProcessError):
            return ""
    return {"commit": git("rev-parse", "HEAD"),
            "uncommitted": bool(git("status", "--porcelain", "shipstudy", "experiments", ":!experiments/results")),
            "package": parallel.package_fingerprint()}


def write(rows: pd.DataFrame, prof: config.Profile, arguments: dict, path: Path | None = None) -> Path:
    """The record: the arguments, the profile, the code, every row and the chosen share."""
    path = path or RESULTS / f"channel_share-{prof.name}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    record = {"experiment": "channel_share", "arguments": arguments, "profile": prof.to_dict(), **_commit(),
              "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), "chosen": choose(rows),
              "rows": rows.to_dict(orient="records")}
    path.write_text(json.dumps(record, indent=1) + "\n")
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--profile", default=os.environ.get("PROFILE", "full"), help="the base profile")
    parser.add_argument("--shares", type=float, nargs="+", default=list(SHARES))
    parser.add_argument("--steps", type=int, default=None, help="training budget (default: the profile's)")
    parser.add_argument("--episodes", type=int, default=128, help="episodes per held-out set and training")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args(argv)
    prof = config.profile(args.profile)
    try:
        rows = run(prof, args.shares, args.steps, args.episodes, args.workers)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    with pd.option_context("display.width", 200, "display.max_columns", 30):
        print(summary(rows))
    print(f"chosen: channel_share = {choose(rows)}; record: {config.shown_path(write(rows, prof, vars(args)))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
