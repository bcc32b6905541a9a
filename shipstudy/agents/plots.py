"""What notebook 05 shows of the trained agents: summary tables, learning curves, episodes drawn (thesis §4.2.3).

Everything here reads the agents' artifacts (:mod:`shipstudy.agents.registry`) and makes a table
or a figure; no stage module imports it, so an edit here never makes a trained agent stale.

* :func:`training_summary`: training time, validation and held-out rates, one row per agent;
* :func:`learning_curve` / :func:`learning_curves` / :func:`learning_curves_figure`: a DQN's
  training episodes binned by training step, and the figure of them;
* :func:`play` / :func:`draw_episodes`: agents sailing one scenario, drawn side by side;
* :func:`encounter_table`: every agent on the same fresh random encounters, played in the
  gymnasium environment (:func:`shipstudy.sim.episode.run_episode`);
* :func:`replay_ratio_figure`: the DQN settings compared (:mod:`shipstudy.agents.replay_ratio`), success
  against training time.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from shipstudy import config
from shipstudy.agents import dqn, registry, training_situations
from shipstudy.agents.task import EVAL_SEED
from shipstudy.sim.env import ShipNavigationEnv
from shipstudy.sim.episode import Episode, outcome, run_episode

DQN_AGENTS = ("irl-dqn", "irl-dqn-paper", "irl-dqn-thesis", "gt-dqn", "penttinen", "penttinen-cpa")
"""The agents trained by a DQN (they have learning curves)."""


# --- tables of the trainings -------------------------------------------------------------------

def _summary_row(name: str, arrays: dict, record: dict) -> dict:
    meta, params = record["meta"], record["params"]
    row = {"agent": name, "training [s]": round(meta.get("seconds", float("nan")), 1)}
    if "ensemble" in meta:  # trained with others as one computation: the time is the ensemble's
        row["trained in an ensemble of"] = len(meta["ensemble"])
    if "dqn" in params:
        row["simulator steps"] = params["dqn"]["total_steps"] * params["task"]["decision_interval"]
        row["steps/s"] = round(meta["steps_per_second"])
    if "validation/score" in arrays:
        best = int(np.flatnonzero(arrays["validation/score"] == arrays["validation/score"].max())[-1])
        row["kept network, at step"] = int(arrays["validation/step"][best])
        row["validation success"] = float(arrays["validation/score"][best])
    for family, res in meta.get("evaluation", {}).items():
        row[f"success, {family}"] = res["success"]
        row[f"collision, {family}"] = res["collision"]
    for family, res in meta.get("evaluation_last_network", {}).items():
        row[f"success, {family}, last network"] = res["success"]
    if "held_out_accuracy" in meta:
        row["held-out accuracy"] = round(meta["held_out_accuracy"], 4)
    return row


def training_summary(names, prof: config.Profile | None = None) -> pd.DataFrame:
    """One row per agent: training time, rate, and (DQNs) validation and held-out rates.

    A DQN keeps the network that validated best during training (success on validation
    episodes drawn like the training ones); the held-out rates are then measured on fresh random
    encounters (:func:`shipstudy.agents.task.evaluate_encounters`, open water and one converging ship).
    """
    rows = []
    for name in names:
        if name == "expert":
            rows.append({"agent": name, "trained on": "nothing (the school's model)"})
            continue
        rows.append(_summary_row(name, *registry.load_or_build(prof, name=name)))
    return pd.DataFrame(rows).set_index("agent")


def learning_curve(episodes: dict[str, np.ndarray], n_bins: int = 20) -> pd.DataFrame:
    """Mean return, success, collision and channel-exit rates of episodes binned by training step.

    Args:
        episodes: per training episode ``(n,)``: ``step``, ``return``, ``success``, ``collided``,
            ``left_channel`` (as :attr:`shipstudy.agents.dqn.TrainResult.episodes`).
        n_bins: number of equal step bins.

    Returns:
        A table with one row per non-empty bin: ``step`` (bin end), ``episodes``, ``return``,
        ``success``, ``collision``, ``left_channel``.
    """
    df = pd.DataFrame({k: episodes[k] for k in ("step", "return", "success", "collided", "left_channel")})
    if df.empty:
        return pd.DataFrame(columns=["step", "episodes", "return", "success", "collision", "left_channel"])
    edges = np.linspace(0, df["step"].max(), n_bins + 1)
    df["bin"] = np.clip(np.searchsorted(edges, df["step"], side="left"), 1, n_bins)
    g = df.groupby("bin")
    out = pd.DataFrame({"step": edges[g.size().index].astype(int), "episodes": g.size().values,
                        "return": g["return"].mean().values, "success": g["success"].mean().values,
                        "collision": g["collided"].mean().values, "left_channel": g["left_channel"].mean().values})
    return out.reset_index(drop=True)


def learning_curves(names, prof: config.Profile | None = None, n_bins: int = 20) -> dict[str, pd.DataFrame]:
    """Agent name -> :func:`learning_curve` table, for the DQN agents among ``names``."""
    out = {}
    for name in names:
        if name in DQN_AGENTS:
            arrays, _ = registry.load_or_build(prof, name=name)
            out[name] = learning_curve(dqn.curves_from_arrays(arrays, "episode"), n_bins)
    return out


# --- figures ---------------------------------------------------------------------------------

def plot_learning_curves(axes, curves: dict[str, pd.DataFrame]) -> None:
    """Plot return and success / collision rates against training steps, one line per agent.

    Args:
        axes: two matplotlib axes (return; rates).
        curves: agent name -> table from :func:`learning_curve`.
    """
    ax_ret, ax_rate = axes
    for name, c in curves.items():
        ax_ret.plot(c["step"], c["return"], label=name)
        line, = ax_rate.plot(c["step"], c["success"], label=f"{name}: success")
        ax_rate.plot(c["step"], c["collision"], ls="--", color=line.get_color(), label=f"{name}: collision")
    ax_ret.set(xlabel="training steps (simulator seconds)", ylabel="mean episode return", title="return")
    ax_rate.set(xlabel="training steps (simulator seconds)", ylabel="share of episodes", ylim=(-0.02, 1.02),
                title="success (solid) and collision (dashed)")
    ax_ret.legend(fontsize=8)
    ax_rate.legend(fontsize=7)


def learning_curves_figure(curves: dict[str, pd.DataFrame]):
    """A figure of return (left) and success / collision rates (right) against training steps."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8), dpi=100)
    plot_learning_curves(axes, curves)
    fig.tight_layout()
    return fig


def replay_ratio_figure(curves: pd.DataFrame):
    """Validation success against training time [s], one line per candidate setting
    (:func:`shipstudy.agents.replay_ratio.compare`'s curves, the mean over seeds at each validation),
    and against simulator steps: what a setting buys per second, and per step of experience."""
    import matplotlib.pyplot as plt

    fig, (ax_time, ax_step) = plt.subplots(1, 2, figsize=(11, 3.8), dpi=100)
    rank = curves.groupby(["candidate", "replicate"], sort=False).cumcount()
    mean = curves.assign(rank=rank).groupby(["candidate", "rank"], sort=False)[
        ["training [s]", "step", "validation success"]].mean().reset_index()
    for name, c in mean.groupby("candidate", sort=False):
        line, = ax_time.plot(c["training [s]"], c["validation success"], marker="o", ms=3, label=name)
        ax_step.plot(c["step"], c["validation success"], marker="o", ms=3, color=line.get_color(), label=name)
    ax_time.set(xlabel="training time [s] (validation left out)", ylabel="validation success", ylim=(-0.02, 1.02),
                title="success against wall time")
    ax_step.set(xlabel="training steps (simulator seconds)", ylabel="validation success", ylim=(-0.02, 1.02),
                title="success against experience")
    ax_time.legend(fontsize=8)
    fig.tight_layout()
    return fig


def play(agent, scenario, seed: int = 0) -> tuple[ShipNavigationEnv, Episode]:
    """Play one scenario to its end in a fresh environment; returns ``(env, episode)`` (the env to draw)."""
    env = ShipNavigationEnv()
    return env, run_episode(agent, scenario, seed, env)


def draw_episodes(played: dict, ncols: int = 3):
    """Draw played episodes (name -> ``(env, episode)`` from :func:`play`) side by side; returns the figure."""
    import matplotlib.pyplot as plt

    nrows = -(-len(played) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4 * ncols, 4 * nrows), dpi=80, squeeze=False)
    for ax, (name, (env, episode)) in zip(axes.ravel(), played.items()):
        env.draw(ax)
        ax.set_title(f"{name}: {outcome(episode)}, {episode.steps} s", fontsize=9)
    for ax in axes.ravel()[len(played):]:
        ax.axis("off")
    fig.tight_layout()
    return fig


# --- all agents on fresh encounters ------------------------------------------------------------

def encounter_table(names, prof: config.Profile | None = None, episodes: int | None = None,
                    seed: int = EVAL_SEED) -> pd.DataFrame:
    """Success, collision and time-out rates of agents on fresh random encounters, in the gymnasium environment.

    Every agent meets the same ``episodes`` open-water runs and single-ship encounters (drawn from
    ``seed``, not a training seed), played one at a time by :func:`play`.

    Returns:
        Rates by agent (rows) and (rate, number of other ships) (columns).
    """
    prof = prof or config.profile()
    episodes = episodes or prof.eval_episodes
    rows = []
    for name in names:
        agent = registry.load(name, prof)
        for n in (0, 1):
            played = [play(agent, training_situations.encounter(np.random.default_rng([seed, n, i]), n))[1]
                      for i in range(episodes)]
            rows.append({"agent": name, "ships": n, "episodes": episodes,
                         "success": np.mean([e.reached and not e.collided for e in played]),
                         "collision": np.mean([e.collided for e in played]),
                         "time out": np.mean([e.truncated for e in played])})
    return pd.DataFrame(rows).pivot(index="agent", columns="ships", values=["success", "collision", "time out"])


def replicate_ranges(reps: pd.DataFrame) -> pd.DataFrame:
    """Per agent and rate of :func:`shipstudy.agents.registry.replicate_scores`: the mean over its
    trainings and the lowest and highest (the seed range), in percent."""
    rates = [c for c in reps.columns if c.endswith(("success", "collision"))]
    by = reps.groupby("agent", sort=False)[rates]
    out = pd.concat({"mean": by.mean(), "lowest": by.min(), "highest": by.max()}, axis=1) * 100
    out = out.swaplevel(axis=1)[[(r, s) for r in rates for s in ("mean", "lowest", "highest")]]
    out.insert(0, ("trainings", ""), reps.groupby("agent", sort=False).size())
    return out.round(1)


def replicate_readings(ranges: pd.DataFrame, rate: str = "1-ships success") -> str:
    """Markdown: which agents' seed ranges of ``rate`` do not overlap (told apart) and which do
    (not told apart by these trainings), written from :func:`replicate_ranges`' table."""
    lo, hi, mean = ranges[(rate, "lowest")], ranges[(rate, "highest")], ranges[(rate, "mean")]
    order = list(mean.sort_values(ascending=False).index)
    apart, together = [], []
    for i, a in enumerate(order):
        for b in order[i + 1:]:
            (apart if lo[a] > hi[b] else together).append((a, b))
    n = int(ranges[("trainings", "")].min())
    lines = [f"On {rate} (held-out encounters, {n} or more trainings per agent; a difference counts only "
             "where the seed ranges do not overlap):"]
    lines += [f"* `{a}` ({lo[a]:.0f}-{hi[a]:.0f} %) is above `{b}` ({lo[b]:.0f}-{hi[b]:.0f} %)." for a, b in apart]
    if together:
        lines.append("* Not told apart (overlapping ranges): " + "; ".join(
            f"`{a}` ({lo[a]:.0f}-{hi[a]:.0f} %) and `{b}` ({lo[b]:.0f}-{hi[b]:.0f} %)" for a, b in together) + ".")
    return "\n".join(lines)
